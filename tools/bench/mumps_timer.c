/* Benchmark aid (not part of the product): preloaded into a benchmark run, it times every
 * MUMPS call Ipopt makes and writes, at exit, the count and seconds of analyses,
 * factorizations and back-solves, the factor size and the peak resident memory as one JSON
 * object to $POISE_MUMPS_STATS. Ipopt 3.11's own linear-solver timers read 0 with MUMPS,
 * so this is the way to split the solve's time of a build older than the report's own counts
 * (solver.factorizations, docs/report.md), and to compare builds alike (docs/benchmarks.md).
 *   POISE_MUMPS_STATS=out.json LD_PRELOAD=build/lib/poise_mumps_timer.so poise clean ...
 * For experiments with MUMPS controls Ipopt 3.11 does not expose, POISE_MUMPS_ICNTL="35=2,12=2"
 * and POISE_MUMPS_CNTL="7=1e-8" override ICNTL(i) / CNTL(i) before every analysis and
 * factorization (1-based, as in the MUMPS manual). POISE_MUMPS_RCM=1 hands MUMPS a reverse
 * Cuthill-McKee ordering of the KKT graph as its own (ICNTL(7) = 1): a banded ordering, which
 * for these problems is banded in time, to compare with SCOTCH's nested dissection. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <time.h>

#include "dmumps_c.h"

static double seconds[4];
static long calls[4];
static long long factor_entries, analysis_estimate;
static double factor_flops, factor_flops_total;
static int order_n, max_front;

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void report(void) {
  const char* path = getenv("POISE_MUMPS_STATS");
  FILE* f = path ? fopen(path, "w") : NULL;
  struct rusage ru;
  if (!f) return;
  getrusage(RUSAGE_SELF, &ru);
  fprintf(f,
          "{\"kkt_order\": %d, \"analyses\": %ld, \"analysis_seconds\": %.4f, \"factorizations\": %ld, "
          "\"factorization_seconds\": %.4f, \"solves\": %ld, \"solve_seconds\": %.4f, "
          "\"factor_entries\": %lld, \"factor_entries_estimate\": %lld, \"factorization_flops\": %.4g, "
          "\"factorization_flops_total\": %.6g, \"max_front_size\": %d, \"peak_rss_mb\": %.1f}\n",
          order_n, calls[1], seconds[1], calls[2], seconds[2], calls[3], seconds[3], factor_entries,
          analysis_estimate, factor_flops, factor_flops_total, max_front, (double)ru.ru_maxrss / 1024.0);
  fclose(f);
}

/* Reverse Cuthill-McKee on the symmetric pattern (1-based irn/jcn); perm[v] = 1-based rank. */
static const int* degree_of;
static int by_degree(const void* a, const void* b) {
  const int x = *(const int*)a, y = *(const int*)b;
  return degree_of[x] != degree_of[y] ? degree_of[x] - degree_of[y] : x - y;
}
static int bfs_last(int start, const int* ptr, const int* adj, int* level, int n, int* queue) {
  int head = 0, tail = 0, i;
  for (i = 0; i < n; ++i) level[i] = -1;
  queue[tail++] = start;
  level[start] = 0;
  while (head < tail) {
    const int v = queue[head++];
    int k;
    for (k = ptr[v]; k < ptr[v + 1]; ++k)
      if (level[adj[k]] < 0) {
        level[adj[k]] = level[v] + 1;
        queue[tail++] = adj[k];
      }
  }
  return queue[tail - 1];
}
static int* rcm_ordering(int n, long long nz, const int* irn, const int* jcn) {
  int* deg = calloc((size_t)n, sizeof(int));
  int* ptr = calloc((size_t)n + 1, sizeof(int));
  int *adj, *fill, *order, *level, *queue, *perm;
  int placed = 0, i;
  long long k;
  for (k = 0; k < nz; ++k)
    if (irn[k] != jcn[k]) deg[irn[k] - 1]++, deg[jcn[k] - 1]++;
  for (i = 0; i < n; ++i) ptr[i + 1] = ptr[i] + deg[i];
  adj = malloc(sizeof(int) * (size_t)(ptr[n] > 0 ? ptr[n] : 1));
  fill = calloc((size_t)n, sizeof(int));
  for (k = 0; k < nz; ++k)
    if (irn[k] != jcn[k]) {
      const int a = irn[k] - 1, b = jcn[k] - 1;
      adj[ptr[a] + fill[a]++] = b;
      adj[ptr[b] + fill[b]++] = a;
    }
  degree_of = deg;
  for (i = 0; i < n; ++i) qsort(adj + ptr[i], (size_t)(ptr[i + 1] - ptr[i]), sizeof(int), by_degree);
  order = malloc(sizeof(int) * (size_t)n);
  level = malloc(sizeof(int) * (size_t)n);
  queue = malloc(sizeof(int) * (size_t)n);
  perm = malloc(sizeof(int) * (size_t)n);
  for (i = 0; i < n; ++i) fill[i] = 0; /* visited */
  while (placed < n) {
    int start = -1, head, v, j, round;
    for (i = 0; i < n; ++i)
      if (!fill[i] && (start < 0 || deg[i] < deg[start])) start = i;
    /* a pseudo-peripheral start, within this component */
    for (round = 0; round < 3; ++round) start = bfs_last(start, ptr, adj, level, n, queue);
    head = placed;
    order[placed++] = start;
    fill[start] = 1;
    while (head < placed) {
      v = order[head++];
      for (j = ptr[v]; j < ptr[v + 1]; ++j)
        if (!fill[adj[j]]) {
          fill[adj[j]] = 1;
          order[placed++] = adj[j];
        }
    }
  }
  for (i = 0; i < n; ++i) perm[order[n - 1 - i]] = i + 1;
  free(deg), free(ptr), free(adj), free(fill), free(order), free(level), free(queue);
  return perm;
}

/* "i=v,i=v": sets ICNTL(i) (integer) or CNTL(i) (real) to v */
static void override_controls(const char* spec, DMUMPS_STRUC_C* id, int integer) {
  while (spec && *spec) {
    char* end;
    const long i = strtol(spec, &end, 10);
    if (*end != '=') return;
    const double v = strtod(end + 1, &end);
    if (integer && i >= 1 && i <= 60) id->icntl[i - 1] = (int)v;
    if (!integer && i >= 1 && i <= 15) id->cntl[i - 1] = v;
    if (*end != ',') return;
    spec = end + 1;
  }
}

void dmumps_c(DMUMPS_STRUC_C* id) {
  static void (*real)(DMUMPS_STRUC_C*) = NULL;
  if (!real) {
    real = (void (*)(DMUMPS_STRUC_C*))dlsym(RTLD_NEXT, "dmumps_c");
    atexit(report);
  }
  const int job = id->job;
  if (job != -1 && job != -2) {
    override_controls(getenv("POISE_MUMPS_ICNTL"), id, 1);
    override_controls(getenv("POISE_MUMPS_CNTL"), id, 0);
  }
  if ((job == 1 || job == 4 || job == 6) && getenv("POISE_MUMPS_RCM")) {
    static int* perm = NULL;
    free(perm);
    perm = rcm_ordering(id->n, id->nnz > 0 ? (long long)id->nnz : (long long)id->nz, id->irn, id->jcn);
    id->perm_in = perm;
    id->icntl[6] = 1;
  }
  const double t0 = now();
  real(id);
  const double dt = now() - t0;
  /* job 4 = analysis + factorization, 5 = factorization + solve, 6 = all: counted as the first */
  const int k = job == 4 || job == 6 ? 1 : job == 5 ? 2 : job;
  if (k >= 1 && k <= 3) {
    seconds[k] += dt;
    calls[k]++;
  }
  if (job == 1 || job == 4 || job == 6) {
    order_n = id->n;
    /* INFOG(20): estimated factor entries (negative: millions) */
    analysis_estimate = id->infog[19] >= 0 ? id->infog[19] : -1000000LL * id->infog[19];
  }
  if (job == 2 || job == 4 || job == 5 || job == 6) {
    /* INFOG(29), the largest over the run (as the report's solver.factor_entries) */
    const long long entries = id->infog[28] >= 0 ? id->infog[28] : -1000000LL * id->infog[28];
    if (entries > factor_entries) factor_entries = entries;
    factor_flops = id->rinfog[2];                                                    /* RINFOG(3) */
    factor_flops_total += id->rinfog[2];
    if (id->infog[10] > max_front) max_front = id->infog[10]; /* INFOG(11) */
  }
}
