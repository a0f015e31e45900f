// Output files are written under a temporary name and renamed when complete, so that a failed
// or killed run never leaves a file that looks finished.
#pragma once

#include <string>
#include <vector>

namespace flexstress {

/// Owns the temporary name of one output file. Construction removes any previous file at
/// `final_path` (a stale result must not survive a failed rerun); Commit() renames the
/// temporary file into place; destruction without Commit() removes the temporary file.
class AtomicOutput {
 public:
  explicit AtomicOutput(std::string final_path);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  /// Where the writer must write: `<final>.partial-<pid>` in the same directory.
  const std::string& temp_path() const { return temp_path_; }
  const std::string& final_path() const { return final_path_; }

  /// Renames the temporary file to the final name. @throws InputError if the rename fails.
  void Commit();

 private:
  std::string final_path_;
  std::string temp_path_;
  bool committed_ = false;
};

/// Removes `path` if it exists (used at the start of a run for every output it will make).
void RemoveStaleOutput(const std::string& path);

/// @throws InputError if `output` names the same file as one of `inputs` (a run removes its
/// outputs first, so it would delete its own input).
void RequireDistinctOutput(const std::string& output, const std::vector<std::string>& inputs);

}  // namespace flexstress
