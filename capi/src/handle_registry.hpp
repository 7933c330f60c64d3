// Handles handed to C callers are never raw object pointers: they are ids from a counter
// that never repeats, looked up in this registry. A destroyed or forged handle is therefore
// just "not found", whatever the caller does with it.
#pragma once
#include <cstdint>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace poise::capi {

enum class HandleKind : uint8_t { Context, Clip, Result, Scene };

class HandleRegistry {
 public:
  static HandleRegistry& instance();

  // Registers an object; `owner` is the id of the context it belongs to (0 for contexts).
  uintptr_t add(HandleKind kind, std::shared_ptr<void> object, uintptr_t owner);
  // The object, or null when the id is unknown or of another kind.
  std::shared_ptr<void> find(uintptr_t id, HandleKind kind) const;
  // Removes an id; returns false if it was not registered as `kind`.
  bool remove(uintptr_t id, HandleKind kind);
  // Removes every object owned by a context, and forgets the ids it owned.
  void removeOwnedBy(uintptr_t owner);
  // The context an id belongs to, or belonged to before it was removed (while that context
  // lives); 0 for contexts, unknown ids and ids of destroyed contexts.
  uintptr_t ownerOf(uintptr_t id) const;

 private:
  struct Entry {
    HandleKind kind;
    uintptr_t owner;
    std::shared_ptr<void> object;
  };
  mutable std::mutex mutex_;
  std::unordered_map<uintptr_t, Entry> entries_;
  std::unordered_map<uintptr_t, uintptr_t> removed_owner_;  // removed id -> its live context
  uintptr_t next_ = 0x5000;  // nonzero; stepped by 16 so values look like aligned pointers
};

template <class T>
std::shared_ptr<T> findHandle(const void* handle, HandleKind kind) {
  return std::static_pointer_cast<T>(HandleRegistry::instance().find(reinterpret_cast<uintptr_t>(handle), kind));
}

}  // namespace poise::capi
