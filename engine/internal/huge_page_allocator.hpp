#pragma once
// An allocator for the engine's big per-disk arrays that asks Linux for transparent huge pages.
//
// Design note. An event touches a random place in the system, so with 10^5-10^6 disks nearly every
// access to the particle, event and calendar arrays also misses the TLB (4 KiB pages: 50,000 pages
// for 200 MB, far more than the TLB holds) and costs a page walk. Blocks of 2 MiB or more are
// aligned to 2 MiB and marked MADV_HUGEPAGE before they are first touched, so the kernel backs them
// with 2 MiB pages where it can (the machines here run THP in "madvise" mode). Smaller blocks, and
// other systems, get plain operator new. Only memory layout changes, never a value: results are
// bit-identical either way.

#include <cstddef>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace vg {

template <class T>
struct HugePageAllocator {
    using value_type = T;
    static constexpr std::size_t kHuge = std::size_t{2} << 20;

    HugePageAllocator() = default;
    template <class U>
    constexpr HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

    T* allocate(std::size_t n) {
        const std::size_t bytes = n * sizeof(T);
        if (bytes < kHuge) return static_cast<T*>(::operator new(bytes));
        const std::size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
        void* p = ::operator new (rounded, std::align_val_t{kHuge});
#if defined(__linux__) && defined(MADV_HUGEPAGE)
        madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure leaves ordinary pages
#endif
        return static_cast<T*>(p);
    }
    void deallocate(T* p, std::size_t n) noexcept {
        const std::size_t bytes = n * sizeof(T);
        if (bytes < kHuge)
            ::operator delete(p);
        else
            ::operator delete (p, std::align_val_t{kHuge});
    }
    template <class U>
    friend constexpr bool operator==(const HugePageAllocator&, const HugePageAllocator<U>&) noexcept {
        return true;
    }
};

// The engine's per-disk arrays.
template <class T>
using BigVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace vg
