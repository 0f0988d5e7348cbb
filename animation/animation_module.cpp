// Anchor of the porter_animation library; the animation sources are listed beside it in CMakeLists.txt.
namespace porter::animation {
const char* moduleName() { return "animation"; }
}  // namespace porter::animation
