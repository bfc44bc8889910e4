/* thread.c - the library's worker threads (contract in thread_impl.h). */
#define _GNU_SOURCE /* sched_getcpu, pthread_attr_setaffinity_np */
#include "thread_impl.h"

#include <sched.h>
#include <signal.h>
#include <stddef.h>

static int create_masked(pthread_t *tid, const pthread_attr_t *attr, void *(*fn)(void *),
                         void *arg)
{
    static const int faults[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGTRAP, SIGABRT};
    sigset_t set, old;
    sigfillset(&set);
    for (size_t k = 0; k < sizeof faults / sizeof faults[0]; k++)
        sigdelset(&set, faults[k]);
    pthread_sigmask(SIG_BLOCK, &set, &old); /* the new thread inherits this mask */
    int rc = pthread_create(tid, attr, fn, arg);
    pthread_sigmask(SIG_SETMASK, &old, NULL);
    return rc;
}

int modal_thread_create(pthread_t *tid, void *(*fn)(void *), void *arg)
{
    return create_masked(tid, NULL, fn, arg);
}

int modal_thread_create_beside(pthread_t *tid, void *(*fn)(void *), void *arg)
{
    cpu_set_t set;
    int cpu = sched_getcpu();
    pthread_attr_t attr;
    if (cpu < 0 || cpu >= CPU_SETSIZE || sched_getaffinity(0, sizeof set, &set) != 0 ||
        !CPU_ISSET(cpu, &set) || CPU_COUNT(&set) < 2 || pthread_attr_init(&attr) != 0)
        return create_masked(tid, NULL, fn, arg);
    CPU_CLR(cpu, &set);
    int rc = pthread_attr_setaffinity_np(&attr, sizeof set, &set) == 0
                 ? create_masked(tid, &attr, fn, arg)
                 : create_masked(tid, NULL, fn, arg);
    pthread_attr_destroy(&attr);
    return rc;
}
