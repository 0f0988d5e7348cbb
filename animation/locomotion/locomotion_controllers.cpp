#include "animation/locomotion/locomotion_controllers.hpp"

#include "animation/generate_animation.hpp"

namespace porter::animation {

LocomotionControllers::LocomotionControllers(const std::vector<Clip>& library) : library_(library) {}

const LocomotionController& LocomotionControllers::of(const Character& mannequin) {
  std::unique_ptr<const LocomotionController>& c = prepared_[&mannequin];
  if (!c) {
    // The built-in library is on the 1.75 m mannequin; taller or shorter ones walk it scaled.
    const double ratio = library_.empty() ? 1.0 : mannequin.height / magic::kLibraryStature;
    c = std::make_unique<const LocomotionController>(mannequin, scaledLibrary(library_, ratio));
  }
  return *c;
}

const LocomotionController* LocomotionControllers::find(const Character& mannequin) const {
  const auto it = prepared_.find(&mannequin);
  return it == prepared_.end() ? nullptr : it->second.get();
}

}  // namespace porter::animation
