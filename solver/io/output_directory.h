// An output directory (--out) that one run owns while it writes, and whose result files form
// one consistent set.
//
// solution.json, trajectory.csv and trajectory.png belong together: a plan, its table and its
// plot. Each file is written atomically (atomic_file.h), but atomic files alone would let a run
// killed between two of them, or two runs writing the same directory, leave one run's JSON
// beside another's CSV.
//
//   OutputDirectory out = OutputDirectory::Open("out/pendulum");  // before the solve
//   ... solve ...
//   out.BeginPublish();                    // removes outputs.json and any old trajectory.png
//   WriteSolutionJson(s, out.Path("solution.json"));   // s.run_id = out.run_id()
//   WriteTrajectoryCsv(s, out.Path("trajectory.csv"));
//   PlotTrajectory(s, out.Path("trajectory.png"), ...);
//   out.EndPublish({"solution.json", "trajectory.csv", "trajectory.png"});  // writes outputs.json
//
// Open creates the directory, takes an exclusive flock(2) on <dir>/.dirtrel.lock (held until
// the object is destroyed: a second run gets a clear error instead of mixing files), checks
// that the directory is writable (before the solve, not after it), and removes temporaries
// (<name>.tmp.<pid>) that a killed run left: with the lock held, no other run is writing them.
//
// outputs.json, written last, names the run id (also in solution.json's "run_id") and the size
// and FNV-1a hash of every file of the set. CheckOutputSet(dir) is what a reader of a result
// directory runs: if the directory has a lock file and solution.json carries a run id, the
// manifest must exist with that run id and every listed file must match it; otherwise the set
// is incomplete (a run was killed while it published) and the reader says so.
#ifndef DIRTREL_SOLVER_IO_OUTPUT_DIRECTORY_H_
#define DIRTREL_SOLVER_IO_OUTPUT_DIRECTORY_H_

#include <string>
#include <vector>

namespace dirtrel {

constexpr char kOutputLockName[] = ".dirtrel.lock";
constexpr char kOutputManifestName[] = "outputs.json";

class OutputDirectory {
 public:
  // @throws InputError naming `dir`: cannot be created or written, or another run holds it.
  static OutputDirectory Open(const std::string& dir);

  OutputDirectory(OutputDirectory&& other) noexcept;
  OutputDirectory& operator=(OutputDirectory&&) = delete;
  OutputDirectory(const OutputDirectory&) = delete;
  ~OutputDirectory();

  const std::string& dir() const { return dir_; }
  const std::string& run_id() const { return run_id_; }
  std::string Path(const std::string& name) const { return dir_ + "/" + name; }
  // The stale temporaries Open removed (file names), for a note to the user.
  const std::vector<std::string>& removed_temporaries() const { return removed_; }

  void BeginPublish() const;
  // @throws InputError if the manifest cannot be written.
  void EndPublish(const std::vector<std::string>& names) const;

 private:
  OutputDirectory(std::string dir, int lock_fd, std::string run_id)
      : dir_(std::move(dir)), lock_fd_(lock_fd), run_id_(std::move(run_id)) {}

  std::string dir_;
  int lock_fd_ = -1;
  std::string run_id_;
  std::vector<std::string> removed_;
};

// See above. Returns "" if the set in `dir` is consistent (or predates run ids), else what is
// wrong, e.g. "out/p/trajectory.csv does not belong to run 5f3a...: the run was killed while it
// wrote its outputs, or another run overwrote it; solve again".
std::string CheckOutputSet(const std::string& dir);

// For a reader of `solution_path`: if it is a solution.json in a result directory, that
// directory's set must be complete (CheckOutputSet). @throws InputError with its message.
void RequireCompleteOutputSet(const std::string& solution_path);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_IO_OUTPUT_DIRECTORY_H_
