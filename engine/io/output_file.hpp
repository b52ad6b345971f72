// Writing output files without ever clobbering anything: every file the program writes (PNG,
// JSON, CSV, screenshots, saved scenes, figures) goes through this module.
//
// - A command checks all of its outputs with check_outputs() before it does any work: an output
//   must be a new name in a writable folder or an existing regular file (never a symbolic link, a
//   device, a FIFO or a folder, which a rename would replace by a plain file), and must not be
//   one of the command's inputs or another of its outputs.
// - An OutputFile is written under a unique temporary name beside the final one (mkstemp), flushed
//   to disk (fsync), then renamed over the final name: a reader sees the old file or the complete
//   new one, never half of it, and two runs writing the same name do not share a temporary file.
// - Every error names the final output path and the system's reason:
//   "cannot write /no/such/dir/out.png: No such file or directory".
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "engine/io/file_error.hpp"

namespace riemlab::io {

// A file a command reads or writes, and what it is to the user, for messages: {"in.json", "the
// scene file"}, {"out.png", "-o"}.
struct NamedFile {
  std::string path;
  std::string role;
};

// Throws FileError (engine/io/file_error.hpp) unless `path` may be written: it does not exist and its
// folder does and is writable, or it is an existing regular file (checked with lstat, so that a
// symbolic link is refused, not followed).
void check_output(const std::string& path);

// check_output() for each output, then that no output is the same file as an input (same device
// and inode; for a name that does not exist yet, the same canonical path) or as another output.
// Throws FileError naming the output, its role and the clash.
void check_outputs(const std::vector<NamedFile>& outputs, const std::vector<NamedFile>& inputs = {});

// One output being written. The constructor checks the path and creates the temporary file;
// commit() puts the contents in place under the final name; until then the final name is
// untouched, and the destructor removes the temporary file of an output never committed.
class OutputFile {
 public:
  explicit OutputFile(std::string path);
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();

  void write(std::string_view bytes);
  // Flushes the contents to disk and closes the temporary file (done by commit() if not before).
  void finish();
  // Renames the temporary file over the final name and flushes the folder's entry.
  void commit();

  const std::string& path() const { return path_; }

 private:
  [[noreturn]] void fail(int error);

  std::string path_;
  std::string temporary_;
  int fd_ = -1;
  bool committed_ = false;
};

// OutputFile(path), write(contents), commit().
void write_file_atomically(const std::string& path, std::string_view contents);

}  // namespace riemlab::io
