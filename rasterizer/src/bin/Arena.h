// Arena: the per-frame bump allocator behind Scene. Draw states, set-up
// triangles and clear commands are allocated here during draw()/clear() on the
// submitting thread and read by the tile workers during finish(); everything is
// released at once by reset() (beginFrame()). Only trivially destructible types
// may live here: no destructor ever runs. Blocks never move, so pointers stay
// valid until reset(). Not thread-safe (only the submitting thread allocates).
//
// Growth: when a block is full a new one is chained (the first blocks are kept
// across frames, so a steady-state frame allocates nothing). Allocation never
// fails; the llvmpipe answer to a full scene ("flush and restart", STYLE.md §3.5)
// is the Rasterizer's: it compares bytesUsed() of the Scene's arenas with its
// budget between primitives, renders what is binned and resets the arenas.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <type_traits>
#include <vector>

namespace tessera::rast {

// Cache-line aligned: the workers' arenas sit side by side (Scene), and each
// allocation writes mOffset — unaligned, two workers would share a line.
class alignas(64) Arena {
public:
    static constexpr std::size_t BLOCK_SIZE = std::size_t{1} << 20; // 1 MiB

    /// Returns `bytes` of storage aligned to `align` (a power of two ≤ 64).
    void* allocate(std::size_t bytes, std::size_t align) {
        std::size_t offset = (mOffset + align - 1) & ~(align - 1);
        if (mCurrent >= mBlocks.size() || offset + bytes > mBlocks[mCurrent].size) {
            nextBlock(bytes + align);
            offset = (mOffset + align - 1) & ~(align - 1);
        }
        mOffset = offset + bytes;
        return mBlocks[mCurrent].data.get() + offset;
    }

    template <class T>
    T* make() {
        static_assert(std::is_trivially_destructible_v<T>, "arena objects are never destroyed");
        return new (allocate(sizeof(T), alignof(T))) T{};
    }

    template <class T>
    T* makeArray(std::size_t count) {
        static_assert(std::is_trivially_destructible_v<T> && std::is_trivially_default_constructible_v<T>,
                      "arena arrays are neither constructed nor destroyed");
        return static_cast<T*>(allocate(sizeof(T) * (count ? count : 1), alignof(T)));
    }

    /// Forgets every allocation; keeps the blocks for the next frame.
    void reset() noexcept {
        mCurrent = 0;
        mOffset = 0;
    }

    /// Bytes handed out since reset() (blocks passed over count whole).
    std::size_t bytesUsed() const noexcept {
        std::size_t total = 0;
        for (std::size_t i = 0; i < mCurrent && i < mBlocks.size(); ++i) total += mBlocks[i].size;
        return total + mOffset;
    }

    std::size_t bytesReserved() const noexcept {
        std::size_t total = 0;
        for (const Block& b : mBlocks) total += b.size;
        return total;
    }

private:
    struct Block {
        std::unique_ptr<std::byte[]> data;
        std::size_t size = 0;
    };

    void nextBlock(std::size_t minBytes) {
        // Reuse a kept block when it is large enough, else insert a new one there.
        std::size_t next = mBlocks.empty() ? 0 : mCurrent + 1;
        while (next < mBlocks.size() && mBlocks[next].size < minBytes) ++next;
        if (next >= mBlocks.size()) {
            Block b;
            b.size = minBytes > BLOCK_SIZE ? minBytes : BLOCK_SIZE;
            b.data = std::make_unique<std::byte[]>(b.size);
            mBlocks.push_back(std::move(b));
            next = mBlocks.size() - 1;
        }
        mCurrent = next;
        mOffset = 0;
    }

    std::vector<Block> mBlocks;
    std::size_t mCurrent = 0;
    std::size_t mOffset = 0;
};

} // namespace tessera::rast
