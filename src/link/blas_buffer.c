/* blas_buffer.c - OpenBLAS's work buffer on transparent huge pages.
 *
 * At its first call OpenBLAS maps a 128 MB buffer for its packed GEMM
 * panels, and every command then touches about 40 of its 4 KB pages, each a
 * page fault (~8.5 us on the machine the README's figures come from): 0.3
 * to 0.4 ms of `modal modes`, `frf`, `comfort` and `step` each.  Advised as
 * huge pages, the same touches take two or three faults.  The static link
 * routes OpenBLAS's mmap calls here (-Wl,--wrap=mmap; glibc's own mappings
 * do not go through the symbol); a kernel without transparent huge pages,
 * or with them off, ignores the advice. */
#define _GNU_SOURCE /* MADV_HUGEPAGE */
#include <stddef.h>
#include <sys/mman.h>
#include <sys/types.h>

/* smaller anonymous mappings (none that modal makes) are left alone */
#define HUGE_FROM ((size_t)32 << 20)

void *__real_mmap(void *addr, size_t len, int prot, int flags, int fd, off_t off);
void *__wrap_mmap(void *addr, size_t len, int prot, int flags, int fd, off_t off);

void *__wrap_mmap(void *addr, size_t len, int prot, int flags, int fd, off_t off)
{
    void *p = __real_mmap(addr, len, prot, flags, fd, off);
#ifdef MADV_HUGEPAGE
    if (p != MAP_FAILED && (flags & MAP_ANONYMOUS) && len >= HUGE_FROM)
        madvise(p, len, MADV_HUGEPAGE);
#endif
    return p;
}
