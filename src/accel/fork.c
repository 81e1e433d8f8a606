/* fork.c: the two-thread build (fork.h).
 * Lessons 17 and 18: a large root's children built side by side. */
#include "fork.h"

void rs_fork_start(rs_fork *f, void *(*run)(void *), void *job)
{
    f->run = run;
    f->job = job;
    f->threaded = pthread_create(&f->thread, NULL, run, job) == 0;
}

void rs_fork_join(rs_fork *f)
{
    if (f->threaded) pthread_join(f->thread, NULL);
    else f->run(f->job);
}
