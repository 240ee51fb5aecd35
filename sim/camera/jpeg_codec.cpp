// The camera's compression (USB head cameras deliver MJPEG): an in-memory libjpeg round
// trip at the given quality, default 4:2:0 chroma subsampling, the islow DCT (the same
// integer arithmetic on every CPU, so frames stay deterministic).
#include <csetjmp>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
// jpeglib.h needs size_t and FILE declared first.
#include <jpeglib.h>
#include <stdexcept>
#include <string>

#include "sim/camera/sensor.hpp"

namespace spotkick::sim {

namespace {

void on_message(j_common_ptr) {}

// libjpeg reports errors through a callback that must not return: it jumps back to the
// setjmp of the caller's frame with the text (setjmp itself must stay in that frame).
struct JpegError {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char text[JMSG_LENGTH_MAX] = {0};

  static void on_error(j_common_ptr info) {
    auto* err = reinterpret_cast<JpegError*>(info->err);
    info->err->format_message(info, err->text);
    std::longjmp(err->jump, 1);
  }
  /// The error manager to hand to a (de)compressor.
  jpeg_error_mgr* attach() {
    jpeg_std_error(&mgr);
    mgr.error_exit = on_error;
    mgr.output_message = on_message;
    return &mgr;
  }
};

}  // namespace

void jpeg_round_trip(const cv::Mat& rgb, int quality, cv::Mat& out) {
  CV_Assert(rgb.type() == CV_8UC3 && rgb.isContinuous());
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  cv::Mat decoded(rgb.rows, rgb.cols, CV_8UC3);
  {
    jpeg_compress_struct c;
    JpegError err;
    c.err = err.attach();
    if (setjmp(err.jump)) {
      jpeg_destroy_compress(&c);
      std::free(buffer);
      throw std::runtime_error(std::string("jpeg encode: ") + err.text);
    }
    jpeg_create_compress(&c);
    jpeg_mem_dest(&c, &buffer, &size);
    c.image_width = static_cast<JDIMENSION>(rgb.cols);
    c.image_height = static_cast<JDIMENSION>(rgb.rows);
    c.input_components = 3;
    c.in_color_space = JCS_RGB;
    jpeg_set_defaults(&c);
    c.dct_method = JDCT_ISLOW;
    jpeg_set_quality(&c, quality, TRUE);
    jpeg_start_compress(&c, TRUE);
    while (c.next_scanline < c.image_height) {
      auto* row = const_cast<JSAMPLE*>(rgb.ptr<unsigned char>(static_cast<int>(c.next_scanline)));
      jpeg_write_scanlines(&c, &row, 1);
    }
    jpeg_finish_compress(&c);
    jpeg_destroy_compress(&c);
  }
  {
    jpeg_decompress_struct d;
    JpegError err;
    d.err = err.attach();
    if (setjmp(err.jump)) {
      jpeg_destroy_decompress(&d);
      std::free(buffer);
      throw std::runtime_error(std::string("jpeg decode: ") + err.text);
    }
    jpeg_create_decompress(&d);
    jpeg_mem_src(&d, buffer, size);
    jpeg_read_header(&d, TRUE);
    d.out_color_space = JCS_RGB;
    d.dct_method = JDCT_ISLOW;
    jpeg_start_decompress(&d);
    while (d.output_scanline < d.output_height) {
      JSAMPLE* row = decoded.ptr<unsigned char>(static_cast<int>(d.output_scanline));
      jpeg_read_scanlines(&d, &row, 1);
    }
    jpeg_finish_decompress(&d);
    jpeg_destroy_decompress(&d);
  }
  std::free(buffer);
  out = decoded;
}

}  // namespace spotkick::sim
