/* The C interface of libspotkick_video.so, the one part of spotkick that links OpenCV's
   videoio (and through it FFmpeg and GStreamer, ~240 shared libraries). The program opens
   it with dlopen only when it records a video (run --record), so no other command pays
   for loading those libraries at start-up. */
#ifndef SPOTKICK_APP_VIDEO_MODULE_H
#define SPOTKICK_APP_VIDEO_MODULE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Opens an MP4 writer for WIDTH x HEIGHT BGR frames: H.264 when FFmpeg has an encoder for
   it, else MPEG-4 part 2. Returns null on failure. MESSAGE (of MESSAGE_SIZE bytes) receives
   the reason for a failure, or a note when the fallback codec was used ("" otherwise). */
void* spotkick_video_open(const char* path, double fps, int width, int height, char* message,
                          size_t message_size);
/* Appends one 8-bit BGR frame with rows STEP bytes apart. Returns 0 on success. */
int spotkick_video_write(void* writer, const unsigned char* bgr, int width, int height,
                         size_t step);
/* Finishes the file and frees the writer. */
void spotkick_video_close(void* writer);

#ifdef __cplusplus
}
#endif

#endif
