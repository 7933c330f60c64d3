#include "handle_registry.hpp"

namespace poise::capi {

HandleRegistry& HandleRegistry::instance() {
  static HandleRegistry registry;
  return registry;
}

uintptr_t HandleRegistry::add(HandleKind kind, std::shared_ptr<void> object, uintptr_t owner) {
  std::lock_guard<std::mutex> lock(mutex_);
  const uintptr_t id = next_;
  next_ += 16;
  entries_.emplace(id, Entry{kind, owner, std::move(object)});
  return id;
}

std::shared_ptr<void> HandleRegistry::find(uintptr_t id, HandleKind kind) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = entries_.find(id);
  if (it == entries_.end() || it->second.kind != kind) return nullptr;
  return it->second.object;
}

bool HandleRegistry::remove(uintptr_t id, HandleKind kind) {
  std::shared_ptr<void> doomed;  // released after the lock, so destructors never run under it
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = entries_.find(id);
    if (it == entries_.end() || it->second.kind != kind) return false;
    doomed = std::move(it->second.object);
    if (it->second.owner) removed_owner_[id] = it->second.owner;
    entries_.erase(it);
  }
  return true;
}

void HandleRegistry::removeOwnedBy(uintptr_t owner) {
  std::vector<std::shared_ptr<void>> doomed;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = entries_.begin(); it != entries_.end();) {
      if (it->second.owner == owner) {
        doomed.push_back(std::move(it->second.object));
        it = entries_.erase(it);
      } else {
        ++it;
      }
    }
    for (auto it = removed_owner_.begin(); it != removed_owner_.end();)
      it = it->second == owner ? removed_owner_.erase(it) : std::next(it);
  }
}

uintptr_t HandleRegistry::ownerOf(uintptr_t id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto live = entries_.find(id);
  if (live != entries_.end()) return live->second.owner;
  auto removed = removed_owner_.find(id);
  return removed == removed_owner_.end() ? 0 : removed->second;
}

}  // namespace poise::capi
