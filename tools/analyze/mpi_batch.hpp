#pragma once
// The cases of a batch analysis (montecarlo, beta-sweep) spread over MPI ranks: `mpirun -np N gnc-analyze
// montecarlo --mpi ...` (docs/deployment.md). Case i runs on rank i mod N; its result, a record of doubles, goes
// to rank 0 as soon as it is done, and rank 0 puts every record in case order and reports progress. Doubles travel
// as MPI_DOUBLE, bit for bit, and each case's inputs depend only on its index, so the result does not depend on the
// rank count. Only rank 0 prints results.
//
// A failure on any rank must not leave the others waiting: gnc-analyze's error handler calls abort_batch(), which
// is MPI_Abort on the whole job (mpirun then exits with that code), and a rank killed by a signal makes mpirun stop
// the job.
#include <functional>
#include <string>
#include <vector>

namespace gnc::analyze {

class MpiBatch {
 public:
  MpiBatch();   // MPI_Init (one session per process)
  ~MpiBatch();  // MPI_Finalize, unless an exception is unwinding (then abort_batch() ends the job)
  MpiBatch(const MpiBatch&) = delete;
  MpiBatch& operator=(const MpiBatch&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }

  // Rank 0's `values` replace every other rank's.
  void broadcast(std::vector<double>& values) const;

  // Runs this rank's cases in index order. On rank 0: every case's record by index, and progress(done) after each
  // record arrives; elsewhere: empty.
  std::vector<std::vector<double>> run(int cases, const std::function<std::vector<double>(int index)>& run_case,
                                       const std::function<void(int done)>& progress) const;

 private:
  int rank_ = 0, size_ = 1;
};

// "gnc-analyze: " or, inside an MPI job of more than one rank, "gnc-analyze: rank R of N: ".
std::string error_prefix();

// Ends the whole MPI job with `exit_code` when this process is inside one; otherwise does nothing.
void abort_batch(int exit_code);

}  // namespace gnc::analyze
