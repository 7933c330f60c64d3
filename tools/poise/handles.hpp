// Owning wrappers for the C API's handles: each destroyed by its own function when it goes out
// of scope, so no command needs a ladder of destroy calls on its error paths.
#pragma once
#include <memory>

#include "poise.h"

namespace poise_cli {

template <class Handle, poise_status (*Destroy)(Handle*)>
struct HandleDestroyer {
  void operator()(Handle* handle) const { Destroy(handle); }
};

using ContextHandle = std::unique_ptr<poise_context, HandleDestroyer<poise_context, poise_context_destroy>>;
using SceneHandle = std::unique_ptr<poise_scene, HandleDestroyer<poise_scene, poise_scene_destroy>>;
using ClipHandle = std::unique_ptr<poise_clip, HandleDestroyer<poise_clip, poise_clip_destroy>>;
using ResultHandle = std::unique_ptr<poise_result, HandleDestroyer<poise_result, poise_result_destroy>>;

// For the C calls that return a new handle through an out-parameter:
//   ResultHandle result; poise_clip_clean(clip, &def, receive(result));
template <class Handle, class Destroyer>
class Receiver {
 public:
  explicit Receiver(std::unique_ptr<Handle, Destroyer>& owner) : owner_(owner) {}
  ~Receiver() { owner_.reset(raw_); }
  operator Handle**() { return &raw_; }

 private:
  std::unique_ptr<Handle, Destroyer>& owner_;
  Handle* raw_ = nullptr;
};

template <class Handle, class Destroyer>
Receiver<Handle, Destroyer> receive(std::unique_ptr<Handle, Destroyer>& owner) {
  return Receiver<Handle, Destroyer>(owner);
}

}  // namespace poise_cli
