// Independent numeric tasks side by side: the exchange searches of a comparative study
// (one per program size) and of the report's criteria. Each task writes its own result and
// draws from its own generator, so the results are the same, bit for bit, whatever the
// number of threads and the order in which the tasks finish. Tasks must not touch GiNaC
// (its reference counts are not atomic): the setups are built before, on one thread.
#pragma once

#include <cstddef>
#include <functional>

namespace harmonid::numeric {

/// The threads that parallel_for uses: HARMONID_THREADS when set (1 to 256), else the
/// hardware's, at most 8.
std::size_t worker_count();

/// Runs task(0) .. task(n - 1), up to worker_count() at a time, and returns when all have
/// ended. An exception thrown by a task is rethrown here, that of the lowest index, after
/// the others have ended.
void parallel_for(std::size_t n, const std::function<void(std::size_t)>& task);

}  // namespace harmonid::numeric
