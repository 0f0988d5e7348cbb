// Plugin "urdf_character": scenes may name a .urdf file as a character type.
#include "plugins/host/plugin_api.hpp"
#include "plugins/urdf_character/urdf_character.hpp"

namespace {

void init(porter::plugins::PluginHost& host) {
  host.registerCharacterLoader(".urdf", porter::plugins::urdf_character::loadUrdfCharacter);
}

}  // namespace

PORTER_PLUGIN("urdf_character", init)
