/* modal.c - the process entry point of the `modal` tool (src/main.c dispatches). */
/* madvise advice beyond POSIX (MADV_POPULATE_WRITE) */
#define _DEFAULT_SOURCE
#include <malloc.h>
#include <stdint.h>
#include <stdlib.h>
#include <sys/mman.h>

#include "cmds.h"

/* OpenBLAS threading costs more than it saves on 39x39 problems; the sweep
 * uses its own worker threads. */
void openblas_set_num_threads(int num_threads);

/* Give the heap its first PREFAULT_BYTES in one call instead of a page
 * fault per page.  On this VM a first touch of an anonymous page costs
 * ~8.5 us, populating it with MADV_POPULATE_WRITE ~0.5 us; the commands of
 * the standard workload touched 250-660 pages each (perf stat -e
 * page-faults), most of them heap: matrices, workspaces, the step run's CSV
 * buffers.  Blocks up to 32 MB come from the heap (not a fresh mmap each),
 * so they reuse the populated pages; with the trim threshold below, freed
 * memory stays.  2 MB: the four commands' faults went from 251/412/353/665
 * to 126/130/132/196; 4 MB saved no more time.  1.25 MB, once OpenBLAS's
 * buffer was on huge pages (src/link/blas_buffer.c): `modes`, `frf` and
 * `comfort` use about that much, and the four commands took 1 ms less than
 * with 2 MB (80 interleaved rounds) although `step` faults the rest of its
 * CSV buffers in.  A kernel without MADV_POPULATE_WRITE (before 5.14)
 * refuses it and nothing changes. */
#define PREFAULT_BYTES (1280u << 10)

static void prefault_heap(void)
{
#ifdef MADV_POPULATE_WRITE
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    char *p = malloc(PREFAULT_BYTES);
    if (!p)
        return;
    uintptr_t page = 4096, a = ((uintptr_t)p + page - 1) & ~(page - 1);
    uintptr_t end = ((uintptr_t)p + PREFAULT_BYTES) & ~(page - 1);
    if (end > a)
        madvise((void *)a, end - a, MADV_POPULATE_WRITE);
    free(p);
#endif
}

int main(int argc, char **argv)
{
    openblas_set_num_threads(1);
    /* Each sweep option allocates and frees its model and modes (~0.5 MB);
     * with glibc's default trim threshold the freed top of the heap went
     * back to the kernel after each option, and the next option faulted it
     * in again: `modal sweep --threads 1` of 1000 options took 64 000 page
     * faults and 5.3 s, 400 and 3.1 s with this (perf stat).  Memory freed
     * is kept for reuse, up to 64 MB. */
    mallopt(M_TRIM_THRESHOLD, 64 << 20);
    if (argc > 1 && argv[1][0] != '-') /* a command: not --version or --help */
        prefault_heap();
    return modal_main_exit(argc, argv);
}
