#include "mpi_batch.hpp"

#include <cstdint>
#include <exception>
#include <stdexcept>

#include <mpi.h>

namespace gnc::analyze {

namespace {

constexpr int kRecordTag = 1;

bool inside_job() {
  int initialized = 0, finalized = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  return initialized && !finalized;
}

}  // namespace

MpiBatch::MpiBatch() {
  if (inside_job()) throw std::logic_error("one MPI batch per process");
  MPI_Init(nullptr, nullptr);
  // Errors of MPI calls end the job with a message (the default), never return codes to be forgotten.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_ARE_FATAL);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiBatch::~MpiBatch() {
  if (std::uncaught_exceptions() == 0 && inside_job()) MPI_Finalize();
}

void MpiBatch::broadcast(std::vector<double>& values) const {
  std::uint64_t n = values.size();
  MPI_Bcast(&n, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  values.resize(n);
  if (n > 0) MPI_Bcast(values.data(), static_cast<int>(n), MPI_DOUBLE, 0, MPI_COMM_WORLD);
}

std::vector<std::vector<double>> MpiBatch::run(int cases,
                                               const std::function<std::vector<double>(int)>& run_case,
                                               const std::function<void(int)>& progress) const {
  std::vector<std::vector<double>> records;
  int done = 0, remote_expected = 0, remote_received = 0;
  if (root()) {
    records.resize(static_cast<std::size_t>(cases));
    for (int i = 0; i < cases; ++i) remote_expected += (i % size_ != 0) ? 1 : 0;
  }
  // A message is [case index, record...].
  const auto receive = [&](bool block) {
    while (remote_received < remote_expected) {
      MPI_Status status;
      int ready = 1;
      if (block)
        MPI_Probe(MPI_ANY_SOURCE, kRecordTag, MPI_COMM_WORLD, &status);
      else
        MPI_Iprobe(MPI_ANY_SOURCE, kRecordTag, MPI_COMM_WORLD, &ready, &status);
      if (!ready) return;
      int count = 0;
      MPI_Get_count(&status, MPI_DOUBLE, &count);
      std::vector<double> message(static_cast<std::size_t>(count));
      MPI_Recv(message.data(), count, MPI_DOUBLE, status.MPI_SOURCE, kRecordTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      const int index = count > 0 ? static_cast<int>(message[0]) : -1;
      if (index < 0 || index >= cases || index % size_ != status.MPI_SOURCE)
        throw std::runtime_error("rank " + std::to_string(status.MPI_SOURCE) + " sent a record for case " +
                                 std::to_string(index) + ", not one of its cases");
      records[static_cast<std::size_t>(index)].assign(message.begin() + 1, message.end());
      ++remote_received;
      progress(++done);
    }
  };
  for (int i = rank_; i < cases; i += size_) {
    std::vector<double> record = run_case(i);
    if (root()) {
      records[static_cast<std::size_t>(i)] = std::move(record);
      progress(++done);
      receive(false);
    } else {
      record.insert(record.begin(), static_cast<double>(i));
      MPI_Send(record.data(), static_cast<int>(record.size()), MPI_DOUBLE, 0, kRecordTag, MPI_COMM_WORLD);
    }
  }
  if (root()) receive(true);
  return records;
}

std::string error_prefix() {
  if (!inside_job()) return "gnc-analyze: ";
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size > 1 ? "gnc-analyze: rank " + std::to_string(rank) + " of " + std::to_string(size) + ": " : "gnc-analyze: ";
}

void abort_batch(int exit_code) {
  if (inside_job()) MPI_Abort(MPI_COMM_WORLD, exit_code);
}

}  // namespace gnc::analyze
