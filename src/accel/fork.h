/* fork.h: the two-thread build shared by the octree and the BSP tree: a part of the
 * tree started on a second thread while this one builds the rest.
 * Lessons 17 and 18: a large root's children are independent subtrees.
 *
 *     rs_fork f;
 *     rs_fork_start(&f, run, job);   ... build this thread's part ...
 *     rs_fork_join(&f);              ... merge job's part ...
 *
 * When no thread can start, rs_fork_join runs the job on this thread instead: the
 * builders make the very same tree either way, so a result never depends on it. */
#ifndef RS_FORK_H
#define RS_FORK_H

#include <pthread.h>
#include <stdbool.h>

typedef struct rs_fork {
    pthread_t thread;
    bool threaded;          /* the job runs on `thread`; false: it waits for rs_fork_join */
    void *(*run)(void *);
    void *job;
} rs_fork;

/* Starts run(job) on a second thread, if one can start. */
void rs_fork_start(rs_fork *f, void *(*run)(void *), void *job);
/* Waits for the job, or runs it here when no thread started. */
void rs_fork_join(rs_fork *f);

#endif
