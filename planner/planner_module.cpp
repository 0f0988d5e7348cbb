// Anchor of the porter_planner library; the planning sources are listed beside it in CMakeLists.txt.
namespace porter::planner {
const char* moduleName() { return "planner"; }
}  // namespace porter::planner
