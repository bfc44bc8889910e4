/* thread_impl.h - the library's worker threads (the sweep's pool, the CSV
 * writer's helper): private to libmodal. */
#ifndef MODAL_THREAD_IMPL_H
#define MODAL_THREAD_IMPL_H

#include <pthread.h>

/* pthread_create with every asynchronous signal (SIGINT, SIGTERM, SIGHUP,
 * ...) blocked in the new thread: a signal to the process then runs the
 * application's handler in one of its own threads, never in a library
 * worker in the middle of its work.  Faults (SIGSEGV, SIGFPE, ...) stay
 * open.  0 or pthread_create's error. */
int modal_thread_create(pthread_t *tid, void *(*fn)(void *), void *arg);

/* The same, the new thread kept off the CPU the caller runs on now (when the
 * process may use two or more): a helper that works beside its caller.  The
 * scheduler here left such a helper on its caller's CPU for a whole run in
 * three runs of ten (`modal step`: 21 ms instead of 13). */
int modal_thread_create_beside(pthread_t *tid, void *(*fn)(void *), void *arg);

#endif
