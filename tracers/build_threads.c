/* Host threads for the builds: see build_threads.h. */
#include "tracers/build_threads.h"

#include <pthread.h>

struct job {
    void (*fn)(void *arg, unsigned k, unsigned n);
    void *arg;
    unsigned k, n;
};

static void *run(void *p)
{
    struct job *j = p;
    j->fn(j->arg, j->k, j->n);
    return NULL;
}

void build_parallel(unsigned n, void (*fn)(void *arg, unsigned k, unsigned n), void *arg)
{
    if (n <= 1) {
        fn(arg, 0, 1);
        return;
    }
    if (n > BUILD_MAX_THREADS)
        n = BUILD_MAX_THREADS;
    pthread_t th[BUILD_MAX_THREADS];
    struct job jobs[BUILD_MAX_THREADS];
    bool started[BUILD_MAX_THREADS] = {false};
    for (unsigned k = 1; k < n; k++) {
        jobs[k] = (struct job){fn, arg, k, n};
        started[k] = pthread_create(&th[k], NULL, run, &jobs[k]) == 0;
    }
    fn(arg, 0, n);
    for (unsigned k = 1; k < n; k++) {
        if (started[k])
            pthread_join(th[k], NULL);
        else
            fn(arg, k, n); /* no thread for it: its range runs here, the result the same */
    }
}

unsigned build_thread_count(unsigned asked)
{
    return asked == 0 ? 1 : asked > BUILD_MAX_THREADS ? BUILD_MAX_THREADS : asked;
}
