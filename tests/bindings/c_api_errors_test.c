/* The C API's contract on every misuse an engine can make: a status code and a message, never
 * a crash or an exception; handles that outlive each other safely. Plain C99.
 *
 *   c_api_errors_test MODELS_DIR */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "reactgan_runtime.h"

static int failures = 0;

#define CHECK(condition)                                                                           \
  do {                                                                                             \
    if (!(condition)) {                                                                            \
      fprintf(stderr, "%s:%d: CHECK(%s) failed; last error: %s\n", __FILE__, __LINE__, #condition, \
              reactgan_last_error());                                                              \
      ++failures;                                                                                  \
    }                                                                                              \
  } while (0)

static int error_mentions(const char* text) { return strstr(reactgan_last_error(), text) != NULL; }

/* A standing pose, 1 m tall, facing +Z, with a frame index added to x. */
static void standing(float* pose, int frame) {
  int j;
  for (j = 0; j < 15; ++j) {
    pose[3 * j] = 0.1f * (float)(j % 3) + 0.01f * (float)frame;
    pose[3 * j + 1] = 1.0f - 0.06f * (float)j;
    pose[3 * j + 2] = 0.02f * (float)(j % 2);
  }
}

int main(int argc, char** argv) {
  char path[4096];
  reactgan_model *model = NULL, *streaming = NULL;
  reactgan_reactor* reactor = NULL;
  float a[20 * 45], b[20 * 45], first[20 * 45], pose[45];
  int f, ready = -1, count = -1, produced = 0;
  if (argc != 2) return 2;
  for (f = 0; f < 20; ++f) standing(a + 45 * f, f);

  CHECK(reactgan_joint_count() == 15);
  CHECK(strcmp(reactgan_joint_name(0), "head") == 0);
  CHECK(reactgan_joint_name(15) == NULL && reactgan_joint_name(-1) == NULL);
  CHECK(strlen(reactgan_version()) >= 5);

  /* Loading: a null path, a missing folder, a file that is not weights. */
  CHECK(reactgan_model_load(NULL, &model) == REACTGAN_ERROR_ARGUMENT && model == NULL);
  CHECK(reactgan_model_load("/no/such/model", &model) == REACTGAN_ERROR_INPUT);
  CHECK(error_mentions("/no/such/model"));
  CHECK(reactgan_model_load(argv[0], &model) == REACTGAN_ERROR_INPUT && model == NULL);
  CHECK(reactgan_model_load(argv[1], NULL) == REACTGAN_ERROR_ARGUMENT);

  snprintf(path, sizeof path, "%s/sbu", argv[1]);
  CHECK(reactgan_model_load(path, &model) == REACTGAN_OK && model != NULL);
  CHECK(strcmp(reactgan_last_error(), "") == 0);
  CHECK(reactgan_model_fps(model) == 15.0f && !reactgan_model_can_stream(model));

  /* Reacting: bad counts, rates, null arrays, NaN. */
  CHECK(reactgan_react(model, a, 0, 15.0f, NULL, b) == REACTGAN_ERROR_ARGUMENT);
  CHECK(reactgan_react(model, a, 20, 0.0f, NULL, b) == REACTGAN_ERROR_ARGUMENT);
  CHECK(reactgan_react(model, a, 20, (float)NAN, NULL, b) == REACTGAN_ERROR_ARGUMENT);
  CHECK(reactgan_react(model, NULL, 20, 15.0f, NULL, b) == REACTGAN_ERROR_ARGUMENT);
  CHECK(reactgan_react(model, a, 20, 15.0f, NULL, NULL) == REACTGAN_ERROR_ARGUMENT);
  CHECK(reactgan_react(NULL, a, 20, 15.0f, NULL, b) == REACTGAN_ERROR_ARGUMENT);
  a[45 * 3 + 3 * 4 + 1] = (float)NAN;
  CHECK(reactgan_react(model, a, 20, 15.0f, NULL, b) == REACTGAN_ERROR_ARGUMENT);
  CHECK(error_mentions("pose 3, joint 4"));
  standing(a + 45 * 3, 3);
  CHECK(reactgan_react(model, a, 20, 15.0f, a, b) == REACTGAN_OK);
  for (f = 0; f < 20 * 45; ++f) CHECK(isfinite(b[f]));
  CHECK(fabsf(b[0] - a[0]) < 0.05f); /* B starts where it stands (here: on A's first pose) */

  /* Streaming: refused by a whole-clip model; the reactor outlives its model. */
  CHECK(reactgan_reactor_create(model, NULL, &reactor) == REACTGAN_ERROR_INPUT && !reactor);
  CHECK(error_mentions("cannot stream"));
  snprintf(path, sizeof path, "%s/sbu-streaming", argv[1]);
  CHECK(reactgan_model_load(path, &streaming) == REACTGAN_OK);
  CHECK(reactgan_model_can_stream(streaming) && reactgan_model_lookahead(streaming) == 2);
  CHECK(reactgan_reactor_create(streaming, a, &reactor) == REACTGAN_OK);
  reactgan_model_free(streaming);
  for (f = 0; f < 20; ++f) {
    CHECK(reactgan_reactor_step(reactor, a + 45 * f, first + 45 * produced, &ready) == REACTGAN_OK);
    CHECK(ready == (f >= 2));
    produced += ready;
  }
  CHECK(reactgan_reactor_frames(reactor) == 20);
  CHECK(reactgan_reactor_pending(reactor) == 2);
  CHECK(reactgan_reactor_finish(reactor, pose, 1, &count) == REACTGAN_ERROR_ARGUMENT);
  CHECK(error_mentions("no room for the 2 poses left"));
  CHECK(reactgan_reactor_finish(reactor, first + 45 * produced, 2, &count) == REACTGAN_OK);
  CHECK(count == 2 && produced + count == 20);
  CHECK(reactgan_reactor_finish(reactor, NULL, 0, &count) == REACTGAN_OK && count == 0);
  /* NaN in a step is refused and changes nothing; reset replays the same reaction. */
  pose[0] = (float)NAN;
  CHECK(reactgan_reactor_step(reactor, pose, b, &ready) == REACTGAN_ERROR_ARGUMENT && !ready);
  CHECK(reactgan_reactor_reset(reactor) == REACTGAN_OK && reactgan_reactor_frames(reactor) == 0);
  for (f = 0; f < 3; ++f)
    CHECK(reactgan_reactor_step(reactor, a + 45 * f, b, &ready) == REACTGAN_OK);
  CHECK(ready && memcmp(b, first, sizeof pose) == 0);
  CHECK(reactgan_reactor_step(NULL, a, b, &ready) == REACTGAN_ERROR_ARGUMENT);
  CHECK(reactgan_reactor_reset(NULL) == REACTGAN_ERROR_ARGUMENT);
  reactgan_reactor_free(reactor);
  reactgan_reactor_free(NULL);
  CHECK(reactgan_reactor_pending(NULL) == 0);

  /* At a game's 60 fps: as many poses of B as of A, the rest as pending says; a rate that
   * is none is refused. */
  snprintf(path, sizeof path, "%s/sbu-streaming", argv[1]);
  CHECK(reactgan_model_load(path, &streaming) == REACTGAN_OK);
  CHECK(reactgan_reactor_create_at_rate(streaming, a, -60.0f, &reactor) == REACTGAN_ERROR_ARGUMENT);
  CHECK(!reactor && error_mentions("fps must be 0"));
  CHECK(reactgan_reactor_create_at_rate(streaming, a, (float)NAN, &reactor) ==
        REACTGAN_ERROR_ARGUMENT);
  CHECK(reactgan_reactor_create_at_rate(streaming, a, 60.0f, &reactor) == REACTGAN_OK);
  produced = 0;
  for (f = 0; f < 20; ++f) {
    CHECK(reactgan_reactor_step(reactor, a + 45 * f, first + 45 * produced, &ready) == REACTGAN_OK);
    produced += ready;
  }
  CHECK(produced > 0 && reactgan_reactor_pending(reactor) == 20 - produced);
  CHECK(reactgan_reactor_finish(reactor, first + 45 * produced, 20 - produced, &count) ==
        REACTGAN_OK);
  CHECK(produced + count == 20);
  for (f = 0; f < 20 * 45; ++f) CHECK(isfinite(first[f]));
  reactgan_reactor_free(reactor);
  reactgan_model_free(streaming);
  reactgan_model_free(model);
  reactgan_model_free(NULL);
  printf("%s\n", failures ? "C API: FAILED" : "C API errors: all checks passed");
  return failures ? 1 : 0;
}
