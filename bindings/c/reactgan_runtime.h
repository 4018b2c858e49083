/* reactgan's runtime for game engines: B's reaction to A's motion, for a whole clip or one
 * frame at a time, from a trained model's generator.safetensors. Plain C (C99): opaque
 * handles, a status code from every call that can fail and the reason in
 * reactgan_last_error(); no C++ exception crosses this boundary. No LibTorch: the library
 * links the Eigen runtime only.
 *
 * Poses are 15 joints x 3 floats (x, y, z in metres, +Y up) in SBU's joint order, see
 * reactgan_joint_name(). A clip is frames such poses, one after another. B comes back in A's
 * world space.
 *
 * A model may serve many threads at once; a reactor belongs to one thread at a time. The
 * last error is per thread. */
#ifndef REACTGAN_RUNTIME_H
#define REACTGAN_RUNTIME_H

#ifdef __cplusplus
extern "C" {
#endif

#if defined(_WIN32) && defined(REACTGAN_BUILDING_RUNTIME)
#define REACTGAN_API __declspec(dllexport)
#elif defined(_WIN32)
#define REACTGAN_API __declspec(dllimport)
#elif defined(__GNUC__)
#define REACTGAN_API __attribute__((visibility("default")))
#else
#define REACTGAN_API
#endif

typedef enum reactgan_status {
  REACTGAN_OK = 0,
  REACTGAN_ERROR_ARGUMENT = 1,      /* a null handle or array, a count out of range, NaN */
  REACTGAN_ERROR_INPUT = 2,         /* the model's files are missing, broken or unsuitable */
  REACTGAN_ERROR_OUT_OF_MEMORY = 3, /* an allocation failed */
  REACTGAN_ERROR_INTERNAL = 4       /* a fault inside reactgan: please report it */
} reactgan_status;

typedef struct reactgan_model reactgan_model;     /* a loaded generator, read-only */
typedef struct reactgan_reactor reactgan_reactor; /* a streaming reaction, frame by frame */

/* The library's version, "MAJOR.MINOR.PATCH". */
REACTGAN_API const char* reactgan_version(void);
/* Why the last call on this thread failed ("" after a success); valid until the next call. */
REACTGAN_API const char* reactgan_last_error(void);
/* The number of joints of a pose (15) and each one's name ("head", "neck", ...); null when
 * joint is out of range. */
REACTGAN_API int reactgan_joint_count(void);
REACTGAN_API const char* reactgan_joint_name(int joint);

/* Loads a model: its folder (holding generator.safetensors) or the .safetensors file. */
REACTGAN_API reactgan_status reactgan_model_load(const char* path, reactgan_model** model);
/* Frees a model; null is allowed. Reactors made from it keep it alive until freed. */
REACTGAN_API void reactgan_model_free(reactgan_model* model);
/* The frame rate the model was trained at (clips at other rates are resampled). */
REACTGAN_API float reactgan_model_fps(const reactgan_model* model);
/* 1 when the model can stream (causal attention), else 0. */
REACTGAN_API int reactgan_model_can_stream(const reactgan_model* model);
/* How many frames of A a streaming model waits for before B's frame (0 when it cannot). */
REACTGAN_API int reactgan_model_lookahead(const reactgan_model* model);

/* B's reaction to a whole clip of A: a holds frames poses at fps frames a second;
 * b_start is B's pose at the start (one pose) or null for where the model places B; b
 * receives frames poses. The same reaction as `reactgan react`. */
REACTGAN_API reactgan_status reactgan_react(const reactgan_model* model, const float* a, int frames,
                                            float fps, const float* b_start, float* b);

/* A streaming reaction from a model that can stream; b_start as for reactgan_react. A's
 * poses come at the model's frame rate (reactgan_model_fps). */
REACTGAN_API reactgan_status reactgan_reactor_create(const reactgan_model* model,
                                                     const float* b_start,
                                                     reactgan_reactor** reactor);
/* The same with A's poses coming, and B's going out, at fps (a game's tick rate, e.g. 60):
 * A is resampled to the model's rate as it comes and B back, exactly as reactgan_react
 * resamples a whole clip at fps. B then comes about 210 ms behind A (at the model's rate:
 * the look-ahead's 133 ms), reactgan_reactor_pending's worth. fps 0 is the model's rate. */
REACTGAN_API reactgan_status reactgan_reactor_create_at_rate(const reactgan_model* model,
                                                             const float* b_start, float fps,
                                                             reactgan_reactor** reactor);
/* A's next pose. When B's pose for an earlier frame became ready (from the lookahead-th
 * call on: frame calls - 1 - lookahead), writes it to b and sets *b_ready to 1, else 0. */
REACTGAN_API reactgan_status reactgan_reactor_step(reactgan_reactor* reactor, const float* a,
                                                   float* b, int* b_ready);
/* Once A has ended: B's remaining poses into b, which has room for capacity poses (at least
 * reactgan_reactor_pending's); *b_count receives how many. */
REACTGAN_API reactgan_status reactgan_reactor_finish(reactgan_reactor* reactor, float* b,
                                                     int capacity, int* b_count);
/* Starts over, from the same start pose, as for a new clip. */
REACTGAN_API reactgan_status reactgan_reactor_reset(reactgan_reactor* reactor);
/* Frames of A given since the start or the last reset. */
REACTGAN_API int reactgan_reactor_frames(const reactgan_reactor* reactor);
/* B's poses reactgan_reactor_finish would return now: the room it needs. */
REACTGAN_API int reactgan_reactor_pending(const reactgan_reactor* reactor);
/* Frees a reactor; null is allowed. */
REACTGAN_API void reactgan_reactor_free(reactgan_reactor* reactor);

#ifdef __cplusplus
}
#endif

#endif /* REACTGAN_RUNTIME_H */
