#pragma once
/// @file
/// Computing many sweep rows on several threads with the output in posture order: each worker has
/// its own musculoskeletal::Workspace and takes the next posture; a row is handed to `emit` on the
/// calling thread as soon as it and every row before it are done, so the order, and the bytes, do
/// not depend on the thread count. At most `window` rows wait for an earlier one (bounded memory).

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "studies/posture_set.hpp"
#include "studies/sweep_row.hpp"

namespace capkit::studies {

struct SweepRunOptions {
  int threads = 1;           ///< ≥ 1 workers
  std::size_t window = 0;    ///< rows computed ahead of the output; 0: 64 per thread (at least 2 chains each)
  /// Postures computed one after another by one worker, each warm-started from the one before
  /// (ichm.hpp "Warm start"; the first of each chain cold): chain c is postures c·chain …
  /// (c + 1)·chain − 1, so the rows depend on the chain length and never on the thread count. 1: no
  /// warm start (every posture cold).
  std::size_t chain = 1;
  /// Rows before `first` are already written (a resumed run): they are not emitted, and computed
  /// only where a chain needs them to warm-start its next rows (so a resumed run writes the bytes an
  /// uninterrupted one would have).
  std::size_t first = 0;
};

/// emit(k, row, line) for k = first … postures.size() − 1 in order, on the calling thread (line =
/// sweep.csv_row(row)). An exception thrown by emit stops the workers and is rethrown.
/// @throws InvalidArgument "run_sweep: argument 'options.threads' ..." unless threads ≥ 1, 'options.chain'
///         unless ≥ 1, 'options.first' beyond the postures.
void run_sweep(const Sweep& sweep, const std::vector<const Posture*>& postures, const SweepRunOptions& options,
               const std::function<void(std::size_t, const SweepRow&, const std::string&)>& emit);

}  // namespace capkit::studies
