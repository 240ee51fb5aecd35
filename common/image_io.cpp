#include "common/image_io.hpp"

#include <jpeglib.h>
#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>

#include "common/error.hpp"

namespace spotkick {

void write_png_file(const std::string& path, int width, int height, int channels,
                    const std::uint8_t* data, std::size_t stride, bool bgr) {
  if (channels != 1 && channels != 3)
    throw InputError(path + ": cannot write the PNG: 1 or 3 channels, got " +
                     std::to_string(channels));
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = channels == 1 ? PNG_FORMAT_GRAY : bgr ? PNG_FORMAT_BGR : PNG_FORMAT_RGB;
  if (!png_image_write_to_file(&image, path.c_str(), 0, data, static_cast<png_int_32>(stride),
                               nullptr))
    throw InputError(path + ": cannot write the PNG: " + image.message);
}

namespace {

Image8 read_png(const std::string& path) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str()))
    throw InputError(path + ": cannot decode the image (broken or truncated): " + image.message);
  image.format = PNG_FORMAT_RGB;  // palette, grey, alpha and 16 bits are converted
  Image8 out;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.pixels.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.pixels.data(), 0, nullptr)) {
    png_image_free(&image);
    throw InputError(path + ": cannot decode the image (broken or truncated): " + image.message);
  }
  return out;
}

// libjpeg reports errors through a callback that must not return: jump back with the text.
struct JpegError {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

// Warnings (a truncated file filled with grey, corrupt data) are counted, not printed: the
// image is refused after decoding.
void on_jpeg_message(j_common_ptr) {}

void on_jpeg_error(j_common_ptr info) {
  JpegError* e = reinterpret_cast<JpegError*>(info->err);
  (*info->err->format_message)(info, e->message);
  std::longjmp(e->jump, 1);
}

Image8 read_jpeg(const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                       &std::fclose);
  if (!file) throw InputError(path + ": cannot open: " + std::strerror(errno));
  jpeg_decompress_struct info;
  JpegError err;
  info.err = jpeg_std_error(&err.mgr);
  err.mgr.error_exit = on_jpeg_error;
  err.mgr.output_message = on_jpeg_message;
  Image8 out;  // before setjmp: no object with a destructor is created after it
  if (setjmp(err.jump)) {
    jpeg_destroy_decompress(&info);
    throw InputError(path + ": cannot decode the image (broken or truncated): " + err.message);
  }
  jpeg_create_decompress(&info);
  jpeg_stdio_src(&info, file.get());
  jpeg_read_header(&info, TRUE);
  info.out_color_space = JCS_RGB;
  jpeg_start_decompress(&info);
  out.width = static_cast<int>(info.output_width);
  out.height = static_cast<int>(info.output_height);
  out.pixels.resize(static_cast<std::size_t>(out.width) * out.height * 3);
  while (info.output_scanline < info.output_height) {
    JSAMPROW row = &out.pixels[static_cast<std::size_t>(info.output_scanline) * out.width * 3];
    jpeg_read_scanlines(&info, &row, 1);
  }
  jpeg_finish_decompress(&info);
  const long warnings = err.mgr.num_warnings;
  if (warnings > 0) {
    (*err.mgr.format_message)(reinterpret_cast<j_common_ptr>(&info), err.message);
    jpeg_destroy_decompress(&info);
    throw InputError(path + ": cannot decode the image (broken or truncated): " + err.message);
  }
  jpeg_destroy_decompress(&info);
  return out;
}

}  // namespace

Image8 read_rgb_image(const std::string& path) {
  unsigned char magic[8] = {0};
  {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!f) throw InputError(path + ": cannot open: " + std::strerror(errno));
    if (std::fread(magic, 1, sizeof magic, f.get()) < 2)
      throw InputError(path + ": not a PNG or JPEG image");
  }
  if (png_sig_cmp(magic, 0, 8) == 0) return read_png(path);
  if (magic[0] == 0xff && magic[1] == 0xd8) return read_jpeg(path);
  throw InputError(path + ": not a PNG or JPEG image");
}

}  // namespace spotkick
