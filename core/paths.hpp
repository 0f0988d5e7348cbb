#pragma once
// Where Porter finds its data directory and the shared real data.
#include <string>

namespace porter {

/// The data/ directory: $PORTER_DATA_DIR if set, else the source tree's data/ recorded at build time.
std::string dataDir();
/// The shared real-data directory (../shared/data next to the source tree), or $PORTER_SHARED_DATA.
std::string sharedDataDir();
/// Resolves `relative` against `baseFile`'s directory when it is not absolute.
std::string resolvePath(const std::string& relative, const std::string& baseFile);

}  // namespace porter
