// porter generate FAMILY --seed N --out SCENE.json: one scene of a generated family (tools/scene_families), valid
// at start and goal, with the margin by which its carrying group fits every passage.
#include <iomanip>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "core/error.hpp"
#include "tools/scene_families/scene_families.hpp"

namespace porter::cli {

int runGenerate(const std::vector<std::string>& args) {
  std::string families;
  for (const std::string& f : generators::familyNames()) families += (families.empty() ? "" : "|") + f;
  Options o(args, "porter generate " + families + " [--seed N] --out SCENE.json");
  const long seed = o.integer("--seed", 1);
  const std::string out = o.value("--out", "");
  const std::string family = o.positional("FAMILY");
  o.finish();
  if (out.empty()) throw Error("missing --out SCENE.json (usage: porter generate " + families + " [--seed N] --out SCENE.json)");
  if (seed < 0) throw Error("--seed must be a non-negative integer, got " + std::to_string(seed));

  const generators::GeneratedScene g = generators::generateScene(family, static_cast<std::uint64_t>(seed));
  generators::writeSceneAtomically(g.scene, out);
  std::cout << std::fixed << std::setprecision(2) << g.scene.name << ": " << g.layout << " (" << g.scene.characters.size()
            << (g.scene.characters.size() == 1 ? " carrier" : " carriers") << "), footprint " << g.groupLength << " x "
            << g.groupWidth << " m; " << g.scene.environment.size() << " environment items\n";
  for (const generators::Passage& p : g.passages)
    std::cout << "  " << p.what << ": " << p.clear << " m for " << p.needed << " m, margin " << p.margin() << " m\n";
  std::cout << "smallest margin " << g.margin() << " m; start and goal valid; wrote " << out << "\n";
  return 0;
}

}  // namespace porter::cli
