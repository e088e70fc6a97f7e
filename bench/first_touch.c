/* What memory a process touches for the first time costs, against touching
 * it again: allocates MB megabytes (2 MiB aligned; with HUGE=1 advised for
 * transparent huge pages), writes one byte per 4 KiB page, then writes the
 * whole buffer; three rounds, the buffer freed after each (the later rounds
 * usually get pages the process had already).
 *   gcc -O2 -o first_touch bench/first_touch.c && ./first_touch 344 1 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <time.h>

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + t.tv_nsec * 1e-9;
}

int main(int argc, char** argv) {
    if (argc < 3) {
        fprintf(stderr, "usage: first_touch MB HUGE(0|1)\n");
        return 2;
    }
    const size_t mb = (size_t)atol(argv[1]), bytes = mb << 20;
    const int huge = atoi(argv[2]);
    for (int round = 1; round <= 3; ++round) {
        const double t0 = now();
        char* p = aligned_alloc((size_t)2 << 20, bytes);
        if (!p) return 1;
        if (huge) madvise(p, bytes, MADV_HUGEPAGE);
        for (size_t i = 0; i < bytes; i += 4096) p[i] = 1;
        const double t1 = now();
        memset(p, 2, bytes);
        const double t2 = now();
        printf("round %d: %zu MB, huge pages %d: first touch %.3f s (%.2f ns/byte), writing it again %.3f s (%.1f GB/s)\n",
               round, mb, huge, t1 - t0, (t1 - t0) * 1e9 / (double)bytes, t2 - t1, (double)bytes / (t2 - t1) * 1e-9);
        free(p);
    }
    return 0;
}
