/* modal.c - the process entry point of the `modal` tool (src/main.c dispatches). */
#include <malloc.h>

#include "cmds.h"

/* OpenBLAS threading costs more than it saves on 39x39 problems; the sweep
 * uses its own worker threads. */
void openblas_set_num_threads(int num_threads);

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
    return modal_main_exit(argc, argv);
}
