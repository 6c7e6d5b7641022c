// TileExecutor: the worker threads that render tiles during finish().
// Threads are created once (Rasterizer constructor) and sleep on a condition
// variable between frames — no spinning. run() publishes a job; each worker
// takes its own tasks first (a contiguous range: neighbouring tiles on one
// core, the same tiles every frame), then any left from the end, each task
// claimed by an atomic flag; run() returns when every task is done. Each task (tile) runs on exactly one thread, so the
// caller's per-tile work needs no locks. With zero threads run() executes the
// tasks in order on the calling thread. Knows nothing about tiles or pixels.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace tessera::rast {

class TileExecutor {
public:
    /// fn(context, taskIndex, threadIndex); threadIndex ∈ [0, max(1, threadCount())).
    using TaskFn = void (*)(void* context, int task, int thread) noexcept;

    /// threads = 0: synchronous; > 0: that many workers; < 0: hardware_concurrency().
    explicit TileExecutor(int threads);
    ~TileExecutor();
    TileExecutor(const TileExecutor&) = delete;
    TileExecutor& operator=(const TileExecutor&) = delete;

    int threadCount() const noexcept { return static_cast<int>(mThreads.size()); }

    /// Runs tasks [0, taskCount) and returns when all have finished.
    void run(int taskCount, TaskFn fn, void* context);

private:
    void workerLoop(int index);

    std::vector<std::thread> mThreads;
    std::mutex mMutex;
    std::condition_variable mWake; ///< workers wait here for a new generation
    std::condition_variable mDone; ///< run() waits here for mBusy == 0
    std::uint64_t mGeneration = 0;
    bool mStop = false;
    int mBusy = 0;
    TaskFn mFn = nullptr;
    void* mContext = nullptr;
    int mTaskCount = 0;
    std::vector<std::atomic<std::uint8_t>> mClaimed; ///< per task of the current run: taken by a worker
};

} // namespace tessera::rast
