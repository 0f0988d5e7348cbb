// A plugin built for another API version (the previous one, before steering methods joined PluginHost): the
// loader must report it and skip it without calling its init, whose PluginHost would not be the one it expects.
#include "plugins/host/plugin_api.hpp"

extern "C" __attribute__((visibility("default"))) int porter_plugin_api_version() {
  return porter::plugins::kPluginApiVersion - 1;
}
extern "C" __attribute__((visibility("default"))) const char* porter_plugin_name() { return "wrong_version"; }
extern "C" __attribute__((visibility("default"))) const char* porter_plugin_init(porter::plugins::PluginHost*) {
  std::abort();  // never reached: the version is checked first
}
