#pragma once
// The prepared locomotion controllers of one motion library, one per mannequin, made when first asked. Preparing
// a controller's tables from the library's clips costs more than animating a trajectory with it, and the same
// mannequin walks the same library again at every replanning and frame rate: the Pipeline owns one of these.
#include <map>
#include <memory>
#include <vector>

#include "animation/locomotion/locomotion_controller.hpp"

namespace porter::animation {

class LocomotionControllers {
public:
  /// library: the clips on the library's stature (magic::kLibraryStature); kept by reference.
  explicit LocomotionControllers(const std::vector<Clip>& library);

  /// The controller of `mannequin` (kept by reference), on the library scaled to its height.
  const LocomotionController& of(const Character& mannequin);
  /// The one already prepared for `mannequin`, or nullptr.
  const LocomotionController* find(const Character& mannequin) const;
  const std::vector<Clip>& library() const { return library_; }

private:
  const std::vector<Clip>& library_;
  std::map<const Character*, std::unique_ptr<const LocomotionController>> prepared_;
};

}  // namespace porter::animation
