/* A game engine's view of reactgan through its C API: B's reaction to A's motion from
 * libreactgan_runtime.so, for a whole clip, or frame by frame with a streaming model (as a
 * game would call it each tick).
 *
 *   react_csv MODEL A.csv [B_START.csv] > B.csv
 *   cc react_csv.c $(pkg-config --cflags --libs reactgan_runtime)
 *
 * MODEL: a model folder (models/sbu, or models/sbu-streaming to stream). A.csv: one frame
 * per line, 45 numbers (x,y,z of SBU's 15 joints, metres, +Y up), an optional header line,
 * at 15 fps. B_START.csv: B's pose at the start (its first line). Prints B's frames like A.csv. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "reactgan_runtime.h"

enum { kValues = 45 };

/* Reads path's poses, one a line, into a new array; returns how many, or -1 after printing
 * why. */
static int read_csv(const char* path, float** poses) {
  FILE* file = fopen(path, "r");
  char line[8192];
  int frames = 0, capacity = 0, line_number = 0;
  if (!file) {
    fprintf(stderr, "%s: %s\n", path, strerror(errno));
    return -1;
  }
  *poses = NULL;
  while (fgets(line, sizeof line, file)) {
    char* cursor = line;
    int count = 0;
    float pose[kValues];
    ++line_number;
    while (count < kValues) {
      char* end;
      const float value = strtof(cursor, &end);
      if (end == cursor) break;
      pose[count++] = value;
      cursor = end;
      while (*cursor == ',' || *cursor == ' ') ++cursor;
    }
    if (count == 0 && line_number == 1) continue; /* a header */
    if (count != kValues) {
      fprintf(stderr, "%s:%d: expected %d numbers, found %d\n", path, line_number, kValues, count);
      fclose(file);
      free(*poses);
      return -1;
    }
    if (frames == capacity) {
      capacity = capacity ? 2 * capacity : 64;
      *poses = realloc(*poses, (size_t)capacity * kValues * sizeof(float));
      if (!*poses) {
        fclose(file);
        return -1;
      }
    }
    memcpy(*poses + (size_t)frames * kValues, pose, sizeof pose);
    ++frames;
  }
  fclose(file);
  return frames;
}

static void print_pose(const float* pose) {
  int i;
  for (i = 0; i < kValues; ++i) printf("%.6f%c", pose[i], i == kValues - 1 ? '\n' : ',');
}

/* Live: one frame of A in, B's frame out once the model's look-ahead has passed. */
static reactgan_status stream(const reactgan_model* model, const float* a, int frames,
                              const float* b_start) {
  reactgan_reactor* reactor = NULL;
  float pose[kValues];
  float* rest = NULL;
  int t, ready, pending, count = 0;
  reactgan_status status = reactgan_reactor_create(model, b_start, &reactor);
  for (t = 0; status == REACTGAN_OK && t < frames; ++t) {
    status = reactgan_reactor_step(reactor, a + (size_t)t * kValues, pose, &ready);
    if (status == REACTGAN_OK && ready) print_pose(pose);
  }
  /* The room finish needs: B's frames still to come. */
  pending = status == REACTGAN_OK ? reactgan_reactor_pending(reactor) : 0;
  rest = malloc((size_t)(pending > 0 ? pending : 1) * kValues * sizeof(float));
  if (status == REACTGAN_OK && !rest) status = REACTGAN_ERROR_OUT_OF_MEMORY;
  if (status == REACTGAN_OK) status = reactgan_reactor_finish(reactor, rest, pending, &count);
  for (t = 0; status == REACTGAN_OK && t < count; ++t) print_pose(rest + (size_t)t * kValues);
  reactgan_reactor_free(reactor);
  free(rest);
  return status;
}

/* Offline: the whole clip at once, as `reactgan react` does it. */
static reactgan_status react_whole(const reactgan_model* model, const float* a, int frames,
                                   const float* b_start) {
  int t;
  float* b = malloc((size_t)frames * kValues * sizeof(float));
  reactgan_status status = b ? REACTGAN_OK : REACTGAN_ERROR_OUT_OF_MEMORY;
  if (status == REACTGAN_OK) status = reactgan_react(model, a, frames, 15.0f, b_start, b);
  for (t = 0; status == REACTGAN_OK && t < frames; ++t) print_pose(b + (size_t)t * kValues);
  free(b);
  return status;
}

int main(int argc, char** argv) {
  reactgan_model* model = NULL;
  float *a = NULL, *start = NULL;
  int frames, start_frames = 0;
  reactgan_status status;
  if (argc != 3 && argc != 4) {
    fprintf(stderr, "usage: %s MODEL A.csv [B_START.csv] > B.csv\n", argv[0]);
    return 2;
  }
  frames = read_csv(argv[2], &a);
  if (argc == 4) start_frames = read_csv(argv[3], &start);
  if (frames <= 0 || start_frames < 0) {
    if (frames == 0) fprintf(stderr, "%s: no frames\n", argv[2]);
    return 1;
  }
  status = reactgan_model_load(argv[1], &model);
  if (status == REACTGAN_OK && reactgan_model_can_stream(model))
    status = stream(model, a, frames, start_frames > 0 ? start : NULL);
  else if (status == REACTGAN_OK)
    status = react_whole(model, a, frames, start_frames > 0 ? start : NULL);
  if (status != REACTGAN_OK) fprintf(stderr, "react_csv: %s\n", reactgan_last_error());
  reactgan_model_free(model);
  free(a);
  free(start);
  return status == REACTGAN_OK ? 0 : 1;
}
