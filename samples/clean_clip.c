/* Cleans a clip through the C API: a progress bar on stderr, Ctrl-C cancels the solve (the
 * best point found so far is still reported), and the JSON report is written.
 *
 * usage: sample_clean_clip FILE [START END] [REPORT.json]
 * exit:  0 solved, 1 error, 2 usage, 3 cancelled or not solved (report written anyway)
 *
 * C99; on POSIX systems the handler is installed with sigaction, elsewhere with signal(). */
#if defined(__unix__) || defined(__APPLE__)
#define _POSIX_C_SOURCE 200809L /* sigaction under -std=c99 */
#endif
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>

#include "poise.h"

/* Set by the Ctrl-C handler, read by the progress callback: the one safe way to cancel
 * from a signal (a handler must not call into the library). */
static volatile sig_atomic_t g_interrupted = 0;

static void on_interrupt(int sig) {
#ifndef SA_RESTART
  /* Plain C signal() may reset the handler on delivery; re-arm it. A second Ctrl-C that
   * lands before this line still kills the program, which is why POSIX uses sigaction. */
  signal(sig, on_interrupt);
#else
  (void)sig;
#endif
  g_interrupted = 1;
}

/* The handler stays installed across deliveries, so a second Ctrl-C (or `timeout`, which
 * signals the child and then its process group) does not kill the solve mid-report. */
static void install_interrupt_handler(void) {
#ifdef SA_RESTART
  struct sigaction sa;
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, NULL);
#else
  signal(SIGINT, on_interrupt);
#endif
}

static int32_t draw_progress(void* user_data, const poise_progress* p) {
  int* last_percent = (int*)user_data;
  const int percent = (int)(p->fraction * 100.0 + 0.5);
  if (percent != *last_percent || p->iteration % 25 == 0) {
    char bar[31];
    int i;
    const int filled = percent * 30 / 100;
    for (i = 0; i < 30; ++i) bar[i] = i < filled ? '#' : '.';
    bar[30] = '\0';
    fprintf(stderr, "\r[%s] %3d%%  step %d/%d  iteration %4d  infeasibility %.2e ", bar, percent, p->step + 1,
            p->step_count, p->iteration, p->infeasibility);
    *last_percent = percent;
  }
  return g_interrupted ? 1 : 0; /* nonzero: stop after this iteration */
}

int main(int argc, char** argv) {
  poise_context* ctx = NULL;
  poise_clip* clip = NULL;
  poise_result* result = NULL;
  poise_cleanup_def def;
  poise_result_info info;
  poise_status s;
  const char* report = "clean_clip.report.json";
  int last_percent = -1;
  int rc = 0;

  if (argc != 2 && argc != 4 && argc != 5) {
    fprintf(stderr, "usage: %s FILE [START END] [REPORT.json]\n", argv[0]);
    return 2;
  }
  if (argc == 5) report = argv[4];
  if (poise_check_version(POISE_HEADER_VERSION) != POISE_OK) {
    fprintf(stderr, "libpoise %s does not fit this program's poise.h\n", poise_version_string());
    return 1;
  }
  install_interrupt_handler();

  if (poise_context_create(NULL, &ctx) != POISE_OK) {
    fprintf(stderr, "%s\n", poise_last_error(NULL));
    return 1;
  }
  s = poise_clip_load(ctx, argv[1], NULL, &clip);
  if (s != POISE_OK) {
    fprintf(stderr, "%s: %s\n", poise_status_name(s), poise_last_error(ctx));
    poise_context_destroy(ctx);
    return 1;
  }

  poise_cleanup_def_default(&def);
  if (argc >= 4) {
    def.range_start = strtod(argv[2], NULL);
    def.range_end = strtod(argv[3], NULL);
  }
  def.progress = draw_progress;
  def.progress_user_data = &last_percent;
  s = poise_clip_clean(clip, &def, &result);
  fprintf(stderr, "\n");
  if (!result) { /* bad options or input: nothing was solved */
    fprintf(stderr, "%s: %s\n", poise_status_name(s), poise_last_error(ctx));
    poise_context_destroy(ctx);
    return 1;
  }

  info.struct_size = sizeof info;
  poise_result_get_info(result, &info);
  printf("%s after %d iterations (%.1f s): %s\n", info.status, info.total_iterations, info.total_seconds,
         info.message);
  printf("residual force %.2g bw; input hand of god %.3f bw -> output %.2g bw\n", info.force_max_bw,
         info.input_hand_of_god_max_bw, info.output_hand_of_god_max_bw);
  if (s == POISE_ERROR_CANCELLED) printf("cancelled: the report holds the best point found so far\n");
  if (poise_result_write_report(result, report) == POISE_OK) {
    printf("report: %s\n", report);
  } else {
    fprintf(stderr, "%s\n", poise_last_error(ctx));
    rc = 1;
  }
  if (rc == 0 && s != POISE_OK) rc = 3;
  poise_context_destroy(ctx); /* also destroys the clip and the result */
  return rc;
}
