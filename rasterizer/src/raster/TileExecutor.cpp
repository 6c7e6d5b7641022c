// TileExecutor (see TileExecutor.h).
#include "raster/TileExecutor.h"

#include "detail/FloatMode.h"

namespace tessera::rast {

TileExecutor::TileExecutor(int threads) {
    if (threads < 0) {
        const unsigned hw = std::thread::hardware_concurrency();
        threads = hw > 0 ? static_cast<int>(hw) : 1;
    }
    mThreads.reserve(static_cast<std::size_t>(threads));
    for (int i = 0; i < threads; ++i) mThreads.emplace_back([this, i] { workerLoop(i); });
}

TileExecutor::~TileExecutor() {
    {
        std::lock_guard<std::mutex> lock(mMutex);
        mStop = true;
    }
    mWake.notify_all();
    for (std::thread& t : mThreads) t.join();
}

void TileExecutor::run(int taskCount, TaskFn fn, void* context) {
    if (taskCount <= 0) return;
    if (mThreads.empty()) {
        const ScopedFlushDenormals ftz; // restored before returning to the caller
        for (int i = 0; i < taskCount; ++i) fn(context, i, 0);
        return;
    }
    {
        std::lock_guard<std::mutex> lock(mMutex);
        mFn = fn;
        mContext = context;
        mTaskCount = taskCount;
        if (mClaimed.size() < static_cast<std::size_t>(taskCount))
            mClaimed = std::vector<std::atomic<std::uint8_t>>(static_cast<std::size_t>(taskCount));
        for (int i = 0; i < taskCount; ++i) mClaimed[static_cast<std::size_t>(i)].store(0, std::memory_order_relaxed);
        mBusy = static_cast<int>(mThreads.size());
        ++mGeneration;
    }
    mWake.notify_all();
    std::unique_lock<std::mutex> lock(mMutex);
    mDone.wait(lock, [this] { return mBusy == 0; });
}

void TileExecutor::workerLoop(int index) {
    std::uint64_t seen = 0;
    for (;;) {
        TaskFn fn;
        void* context;
        int count;
        {
            std::unique_lock<std::mutex> lock(mMutex);
            mWake.wait(lock, [&] { return mStop || mGeneration != seen; });
            if (mStop) return;
            seen = mGeneration;
            fn = mFn;
            context = mContext;
            count = mTaskCount;
        }
        // The mutex above orders the job fields and every write made by the
        // submitting thread (bins, arena) before these reads.
        const ScopedFlushDenormals ftz;
        // First this worker's own tasks: a contiguous range (its index-th of
        // threadCount()), so neighbouring tiles — whose planes' rows meet in
        // shared cache lines and adjacent-line prefetches — are rendered by the
        // same core, and a tile by the same worker frame after frame. Handing
        // out tiles in order from one counter put neighbours on different
        // cores: the fill-bound benchmarks then ran no faster on two threads
        // than on one (tessera-bench-perf's flat overdraw 1.10×, now 2.0×).
        // Then, from the end, any task no worker has taken yet, so no worker
        // idles while work is left.
        const int n = static_cast<int>(mThreads.size());
        auto claim = [&](int task) {
            return mClaimed[static_cast<std::size_t>(task)].exchange(1, std::memory_order_relaxed) == 0;
        };
        const int first = static_cast<int>(static_cast<long long>(count) * index / n);
        const int last = static_cast<int>(static_cast<long long>(count) * (index + 1) / n);
        for (int task = first; task < last; ++task)
            if (claim(task)) fn(context, task, index);
        for (int task = count - 1; task >= 0; --task)
            if (claim(task)) fn(context, task, index);
        {
            std::lock_guard<std::mutex> lock(mMutex);
            if (--mBusy == 0) mDone.notify_one();
        }
    }
}

} // namespace tessera::rast
