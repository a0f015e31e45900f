// Output files are written under a temporary name and renamed when complete, so that a failed
// or killed run never leaves a file that looks finished.
#pragma once

#include <string>
#include <utility>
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

/// All outputs of one run, committed together (docs/file-formats.md §1.7). While a transaction
/// is open, AtomicOutput::Commit() only hands its finished temporary file over; Commit() here
/// renames them all, the `primary` output (the one a Makefile rule names as its target) last,
/// so that a run killed between two renames leaves its target missing and make reruns it.
/// Destruction without Commit() removes every temporary file handed over: a run whose later
/// output fails leaves none of its outputs.
class OutputTransaction {
 public:
  explicit OutputTransaction(std::string primary);
  ~OutputTransaction();
  OutputTransaction(const OutputTransaction&) = delete;
  OutputTransaction& operator=(const OutputTransaction&) = delete;
  void Commit();
  /// The open transaction of this thread, or nullptr.
  static OutputTransaction* Current();
  void Adopt(const std::string& temp_path, const std::string& final_path);

 private:
  std::string primary_;
  std::vector<std::pair<std::string, std::string>> files_;  ///< (temporary, final) in hand-over order
  OutputTransaction* outer_ = nullptr;
  bool committed_ = false;
};

/// Removes `path` if it is a file (used at the start of a run for every output it will make),
/// and the temporary files `<path>.partial-<pid>` of runs that are no longer alive (a killed
/// run cannot clean up after itself).
/// @throws InputError if `path` is a directory.
void RemoveStaleOutput(const std::string& path);

/// @throws InputError if `output` names the same file as one of `inputs` (a run removes its
/// outputs first, so it would delete its own input).
void RequireDistinctOutput(const std::string& output, const std::vector<std::string>& inputs);

}  // namespace flexstress
