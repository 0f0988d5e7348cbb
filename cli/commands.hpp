#pragma once
// One function per subcommand; each returns the process exit status.
#include <string>
#include <vector>

namespace porter::cli {

int runInfo(const std::vector<std::string>& args);
int runPlan(const std::vector<std::string>& args);
int runBench(const std::vector<std::string>& args);
int runVerify(const std::vector<std::string>& args);
int runPlugins(const std::vector<std::string>& args);
int runImportOmpl(const std::vector<std::string>& args);

}  // namespace porter::cli
