#pragma once
// Output files written atomically: into a temporary file in the target's folder, flushed, closed and checked,
// then renamed over the target. A reader (or the next run) sees the old file or the whole new one, never a part.
// The rename guards against an interrupted process; there is no fsync, so a power cut may still lose the write.
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>

namespace porter {

/// Replaces the file at `path` with `bytes`, atomically. Throws porter::Error naming `path` when the folder is
/// missing, the temporary can't be written or the rename fails; the old file and no temporary are left then.
void writeFileAtomically(const std::string& path, std::string_view bytes);

/// The same, for a writer that streams: `write` fills the stream; if it throws, the exception passes through,
/// the temporary is removed and the old file is left as it was.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

/// A file being written: stream() into it, then commit() to put it in place. Destroyed without commit() (a
/// failure or an exception on the way), it removes its temporary and leaves the target untouched.
class AtomicFile {
public:
  /// Opens the temporary next to `path`; throws porter::Error naming `path` when it can't.
  explicit AtomicFile(std::string path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  std::ostream& stream();
  /// Flushes, closes and checks the temporary, then renames it over the target. Throws porter::Error naming
  /// the target on any failure (the temporary is removed).
  void commit();

  const std::string& path() const { return path_; }
  const std::string& temporaryPath() const { return tmp_; }

private:
  std::string path_, tmp_;
  std::unique_ptr<std::ofstream> out_;
  bool committed_ = false;
};

}  // namespace porter
