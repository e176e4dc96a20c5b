#include "util/image_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <jpeglib.h>
#include <png.h>

#include <opencv2/imgproc.hpp>

#include "util/error.hpp"
#include "util/file_io.hpp"
#include "util/limits.hpp"
#include "util/opencv_io_plugin.hpp"

namespace mvreid {

namespace {

std::uint32_t be16(const unsigned char* p) { return static_cast<std::uint32_t>(p[0]) << 8 | p[1]; }
std::uint32_t be32(const unsigned char* p) { return be16(p) << 16 | be16(p + 2); }
std::uint32_t le16(const unsigned char* p) { return static_cast<std::uint32_t>(p[1]) << 8 | p[0]; }
std::uint32_t le32(const unsigned char* p) { return le16(p + 2) << 16 | le16(p); }

// Thrown inside the header parsers when the bytes end before the header does.
struct HeaderCut {};

class HeaderBytes {
public:
  HeaderBytes(const unsigned char* data, std::size_t size) : data_(data), size_(size) {}
  const unsigned char* at(std::size_t offset, std::size_t count) const {
    if (offset > size_ || count > size_ - offset) throw HeaderCut{};
    return data_ + offset;
  }
  std::size_t size() const { return size_; }

private:
  const unsigned char* data_;
  std::size_t size_;
};

ImageHeader jpegHeader(const HeaderBytes& b, const std::string& name) {
  // The marker segments up to the first start-of-frame marker.
  std::size_t pos = 2;
  for (;;) {
    if (*b.at(pos, 1) != 0xFF) throw Error(name, "", "", "JPEG header is damaged (no marker at byte " + std::to_string(pos) + ")");
    while (*b.at(pos, 1) == 0xFF) ++pos;  // fill bytes
    const unsigned marker = *b.at(pos, 1);
    ++pos;
    if (marker == 0xD8 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) continue;  // no length
    if (marker == 0xD9 || marker == 0xDA)
      throw Error(name, "", "", "JPEG has no frame header before its image data");
    const std::uint32_t length = be16(b.at(pos, 2));
    if (length < 2) throw Error(name, "", "", "JPEG header is damaged (a segment of length " + std::to_string(length) + ")");
    const bool sof = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (sof) {
      const unsigned char* f = b.at(pos + 2, 6);
      ImageHeader h{"JPEG", static_cast<int>(be16(f + 3)), static_cast<int>(be16(f + 1))};
      if (h.height == 0) throw Error(name, "", "size", "JPEG declares a height of 0 (defined later by a DNL marker, which is not supported)");
      checkImageSize(h.width, h.height, name);
      return h;
    }
    pos += length;
  }
}

ImageHeader pngHeader(const HeaderBytes& b, const std::string& name) {
  const unsigned char* ihdr = b.at(8, 25);
  if (be32(ihdr) != 13 || std::memcmp(ihdr + 4, "IHDR", 4) != 0)
    throw Error(name, "", "", "PNG header is damaged (no IHDR chunk first)");
  const std::uint32_t w = be32(ihdr + 8), h = be32(ihdr + 12);
  // Beyond 2^31 the number itself is the problem; report it as it is.
  checkImageSize(w, h, name);
  return {"PNG", static_cast<int>(w), static_cast<int>(h)};
}

ImageHeader bmpHeader(const HeaderBytes& b, const std::string& name) {
  const std::uint32_t dib = le32(b.at(14, 4));
  long long w = 0, h = 0;
  if (dib == 12) {
    w = le16(b.at(18, 2));
    h = le16(b.at(20, 2));
  } else if (dib >= 40) {
    w = static_cast<std::int32_t>(le32(b.at(18, 4)));
    h = static_cast<std::int32_t>(le32(b.at(22, 4)));
    if (h < 0) h = -h;  // top-down rows
  } else {
    throw Error(name, "", "", "BMP header is damaged (an info header of " + std::to_string(dib) + " bytes)");
  }
  checkImageSize(w, h, name);
  return {"BMP", static_cast<int>(w), static_cast<int>(h)};
}

ImageHeader tiffHeader(const HeaderBytes& b, const std::string& name) {
  const bool little = b.at(0, 1)[0] == 'I';
  const auto u16 = [&](std::size_t at) { return little ? le16(b.at(at, 2)) : be16(b.at(at, 2)); };
  const auto u32 = [&](std::size_t at) { return little ? le32(b.at(at, 4)) : be32(b.at(at, 4)); };
  if (u16(2) != 42) throw Error(name, "", "", "is a BigTIFF or a damaged TIFF (only classic TIFF is read)");
  const std::size_t ifd = u32(4);
  const std::uint32_t entries = u16(ifd);
  long long w = -1, h = -1;
  for (std::uint32_t i = 0; i < entries; ++i) {
    const std::size_t e = ifd + 2 + 12 * static_cast<std::size_t>(i);
    const std::uint32_t tag = u16(e), type = u16(e + 2);
    if (tag != 256 && tag != 257) continue;
    const long long value = type == 3 ? u16(e + 8) : type == 4 ? u32(e + 8) : -1;
    if (value < 0) throw Error(name, "", "", "TIFF header is damaged (image size of type " + std::to_string(type) + ")");
    (tag == 256 ? w : h) = value;
  }
  if (w < 0 || h < 0) throw Error(name, "", "", "TIFF header is damaged (no image width or length)");
  checkImageSize(w, h, name);
  return {"TIFF", static_cast<int>(w), static_cast<int>(h)};
}

ImageHeader pnmHeader(const HeaderBytes& b, const std::string& name) {
  // "P6 <width> <height> ..." with whitespace and # comments between the fields.
  std::size_t pos = 2;
  long long values[2] = {0, 0};
  for (long long& v : values) {
    for (;;) {
      const unsigned char c = *b.at(pos, 1);
      if (c == '#') {
        while (*b.at(pos, 1) != '\n') ++pos;
      } else if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
        ++pos;
      } else {
        break;
      }
    }
    int digits = 0;
    while (*b.at(pos, 1) >= '0' && *b.at(pos, 1) <= '9') {
      if (++digits > 9) throw Error(name, "", "size", "PNM declares a size beyond 999999999 pixels");
      v = v * 10 + (*b.at(pos, 1) - '0');
      ++pos;
    }
    if (digits == 0) throw Error(name, "", "", "PNM header is damaged (no width or height)");
  }
  checkImageSize(values[0], values[1], name);
  return {"PNM", static_cast<int>(values[0]), static_cast<int>(values[1])};
}

ImageHeader webpHeader(const HeaderBytes& b, const std::string& name) {
  const unsigned char* chunk = b.at(12, 4);
  long long w = 0, h = 0;
  if (std::memcmp(chunk, "VP8X", 4) == 0) {
    const unsigned char* c = b.at(24, 6);
    w = 1 + (c[0] | c[1] << 8 | c[2] << 16);
    h = 1 + (c[3] | c[4] << 8 | c[5] << 16);
  } else if (std::memcmp(chunk, "VP8 ", 4) == 0) {
    const unsigned char* c = b.at(23, 7);
    if (c[0] != 0x9D || c[1] != 0x01 || c[2] != 0x2A) throw Error(name, "", "", "WebP header is damaged (no VP8 start code)");
    w = le16(c + 3) & 0x3FFF;
    h = le16(c + 5) & 0x3FFF;
  } else if (std::memcmp(chunk, "VP8L", 4) == 0) {
    const unsigned char* c = b.at(20, 5);
    if (c[0] != 0x2F) throw Error(name, "", "", "WebP header is damaged (no VP8L signature)");
    const std::uint32_t bits = le32(c + 1);
    w = 1 + (bits & 0x3FFF);
    h = 1 + ((bits >> 14) & 0x3FFF);
  } else {
    throw Error(name, "", "", "WebP header is damaged (unknown chunk)");
  }
  checkImageSize(w, h, name);
  return {"WebP", static_cast<int>(w), static_cast<int>(h)};
}

// ------------------------------------------------------------------ JPEG through libjpeg

constexpr int kMaxJpegScans = 1000;  // a progressive file needs about 10; thousands only stall

struct JpegErrors {
  jpeg_error_mgr pub;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
  int warnings;
};

void jpegErrorExit(j_common_ptr cinfo) {
  auto* e = reinterpret_cast<JpegErrors*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, e->message);
  std::longjmp(e->jump, 1);
}

void jpegEmitMessage(j_common_ptr cinfo, int level) {
  if (level >= 0) return;  // trace messages
  auto* e = reinterpret_cast<JpegErrors*>(cinfo->err);
  if (e->warnings++ == 0) (*cinfo->err->format_message)(cinfo, e->message);
}

void jpegOutputMessage(j_common_ptr) {}

void jpegProgress(j_common_ptr cinfo) {
  auto* d = reinterpret_cast<j_decompress_ptr>(cinfo);
  if (d->input_scan_number <= kMaxJpegScans) return;
  auto* e = reinterpret_cast<JpegErrors*>(cinfo->err);
  std::snprintf(e->message, sizeof e->message, "more than %d scans", kMaxJpegScans);
  std::longjmp(e->jump, 1);
}

// Decodes into `out` (BGR) or, for CMYK files, only checks that every scanline decodes.
// Returns "" or libjpeg's reason. What outlives a longjmp lives in the caller's frame.
std::string decodeJpeg(const unsigned char* data, std::size_t size, cv::Mat& out, bool& cmyk, JpegErrors& errors) {
  jpeg_decompress_struct cinfo;
  jpeg_progress_mgr progress;
  std::memset(&errors, 0, sizeof errors);
  cinfo.err = jpeg_std_error(&errors.pub);
  errors.pub.error_exit = jpegErrorExit;
  errors.pub.emit_message = jpegEmitMessage;
  errors.pub.output_message = jpegOutputMessage;
  progress.progress_monitor = jpegProgress;
  if (setjmp(errors.jump)) {
    jpeg_destroy_decompress(&cinfo);
    return errors.message;
  }
  jpeg_create_decompress(&cinfo);
  cinfo.progress = &progress;
  cinfo.mem->max_memory_to_use = 768L << 20;
  jpeg_mem_src(&cinfo, data, static_cast<unsigned long>(size));
  jpeg_read_header(&cinfo, TRUE);
  cmyk = cinfo.num_components == 4;
  cinfo.out_color_space = cmyk ? JCS_CMYK : JCS_EXT_BGR;
  jpeg_start_decompress(&cinfo);
  JSAMPARRAY row = nullptr;
  if (cmyk) {
    row = (*cinfo.mem->alloc_sarray)(reinterpret_cast<j_common_ptr>(&cinfo), JPOOL_IMAGE,
                                      cinfo.output_width * cinfo.output_components, 1);
  } else {
    out.create(static_cast<int>(cinfo.output_height), static_cast<int>(cinfo.output_width), CV_8UC3);
  }
  while (cinfo.output_scanline < cinfo.output_height) {
    JSAMPROW target = cmyk ? row[0] : out.ptr(static_cast<int>(cinfo.output_scanline));
    if (jpeg_read_scanlines(&cinfo, &target, 1) != 1) break;
  }
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  return errors.warnings ? errors.message : "";
}

// ------------------------------------------------------------------ PNG through libpng

struct PngState {
  const unsigned char* data;
  std::size_t size, pos;
  char message[256];
};

void pngRead(png_structp png, png_bytep out, png_size_t count) {
  auto* s = static_cast<PngState*>(png_get_io_ptr(png));
  if (s->size - s->pos < count) png_error(png, "the file ends inside the image data");
  std::memcpy(out, s->data + s->pos, count);
  s->pos += count;
}

void pngError(png_structp png, png_const_charp message) {
  auto* s = static_cast<PngState*>(png_get_error_ptr(png));
  std::snprintf(s->message, sizeof s->message, "%s", message);
  png_longjmp(png, 1);
}

void pngWarning(png_structp, png_const_charp) {}  // ancillary chunks only: never printed

// The conversions of OpenCV's PNG reader for IMREAD_COLOR, so the pixels are those of cv::imread.
std::string decodePng(const unsigned char* data, std::size_t size, cv::Mat& out, PngState& state) {
  state = PngState{data, size, 0, {}};
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, pngError, pngWarning);
  if (!png) return "out of memory";
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return "out of memory";
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return state.message;
  }
  png_set_read_fn(png, &state, pngRead);
  png_set_user_limits(png, kMaxImageSide, kMaxImageSide);
  png_set_chunk_malloc_max(png, 16u << 20);
  png_read_info(png, info);
  const png_uint_32 width = png_get_image_width(png, info), height = png_get_image_height(png, info);
  const int depth = png_get_bit_depth(png, info), type = png_get_color_type(png, info);
  if (static_cast<long long>(width) * height > kMaxImagePixels) png_error(png, "image too large");
  if (depth == 16) png_set_strip_16(png);
  png_set_strip_alpha(png);
  if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if ((type & PNG_COLOR_MASK_COLOR) == 0 && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (type & PNG_COLOR_MASK_COLOR) {
    png_set_bgr(png);
  } else {
    png_set_gray_to_rgb(png);
  }
  const int passes = png_set_interlace_handling(png);
  png_read_update_info(png, info);
  out.create(static_cast<int>(height), static_cast<int>(width), CV_8UC3);
  for (int pass = 0; pass < passes; ++pass)
    for (png_uint_32 y = 0; y < height; ++y) png_read_row(png, out.ptr(static_cast<int>(y)), nullptr);
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return "";
}

// ------------------------------------------------------------------ JPEG writing

struct JpegWriteErrors {
  jpeg_error_mgr pub;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void jpegWriteErrorExit(j_common_ptr cinfo) {
  auto* e = reinterpret_cast<JpegWriteErrors*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, e->message);
  std::longjmp(e->jump, 1);
}

// Returns "" or libjpeg's reason; `out` and `outSize` (libjpeg's buffer) belong to the caller.
std::string compressJpeg(const cv::Mat& image, int quality, unsigned char*& out, unsigned long& outSize,
                         JpegWriteErrors& errors) {
  jpeg_compress_struct cinfo;
  std::memset(&errors, 0, sizeof errors);
  cinfo.err = jpeg_std_error(&errors.pub);
  errors.pub.error_exit = jpegWriteErrorExit;
  errors.pub.output_message = jpegOutputMessage;
  if (setjmp(errors.jump)) {
    jpeg_destroy_compress(&cinfo);
    return errors.message;
  }
  jpeg_create_compress(&cinfo);
  jpeg_mem_dest(&cinfo, &out, &outSize);
  cinfo.image_width = static_cast<JDIMENSION>(image.cols);
  cinfo.image_height = static_cast<JDIMENSION>(image.rows);
  const bool colour = image.channels() == 3;
  cinfo.input_components = colour ? 3 : 1;
  cinfo.in_color_space = colour ? JCS_EXT_BGR : JCS_GRAYSCALE;
  jpeg_set_defaults(&cinfo);
  jpeg_set_quality(&cinfo, quality, TRUE);  // baseline tables, as OpenCV asks
  jpeg_start_compress(&cinfo, TRUE);
  while (cinfo.next_scanline < cinfo.image_height) {
    JSAMPROW row = const_cast<JSAMPROW>(image.ptr(static_cast<int>(cinfo.next_scanline)));
    jpeg_write_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_compress(&cinfo);
  jpeg_destroy_compress(&cinfo);
  return "";
}

}  // namespace

std::string encodeJpeg(const cv::Mat& image, int quality, const std::string& name) {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 3 && image.channels() != 1))
    throw Error(name, "", "", "cannot be written as JPEG (an 8-bit colour or grey image is needed)");
  if (quality < 1 || quality > 100)
    throw Error(name, "", "quality", "expected a JPEG quality of 1 to 100, got " + std::to_string(quality));
  unsigned char* out = nullptr;
  unsigned long outSize = 0;
  JpegWriteErrors errors;
  const std::string problem = compressJpeg(image, quality, out, outSize, errors);
  std::string bytes;
  if (problem.empty() && out) bytes.assign(reinterpret_cast<const char*>(out), outSize);
  std::free(out);
  if (!problem.empty()) throw Error(name, "", "", "cannot be encoded as JPEG (" + problem + ")");
  return bytes;
}

std::string imageLimitText() {
  return "at most " + std::to_string(kMaxImageSide) + " pixels a side and " + std::to_string(kMaxImagePixels / 1000000) +
         " megapixels";
}

void checkImageSize(long long width, long long height, const std::string& name) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width <= 0 || height <= 0) throw Error(name, "", "size", "declares " + size + " pixels (an empty image)");
  if (width > kMaxImageSide || height > kMaxImageSide || width * height > kMaxImagePixels)
    throw Error(name, "", "size", "declares " + size + " pixels, more than this program decodes (" + imageLimitText() + ")");
}

ImageHeader readImageHeader(const unsigned char* data, std::size_t size, const std::string& name, bool whole,
                            bool* needMore) {
  if (needMore) *needMore = false;
  const HeaderBytes b(data, size);
  const auto starts = [&](const char* magic, std::size_t n) { return size >= n && std::memcmp(data, magic, n) == 0; };
  try {
    if (size == 0) throw Error(name, "", "", "is empty (0 bytes)");
    if (starts("\xFF\xD8\xFF", 3)) return jpegHeader(b, name);
    if (starts("\x89PNG\r\n\x1A\n", 8)) return pngHeader(b, name);
    if (starts("BM", 2) && size >= 14) return bmpHeader(b, name);
    if (starts("II*\0", 4) || starts("MM\0*", 4) || starts("II+\0", 4) || starts("MM\0+", 4)) return tiffHeader(b, name);
    if (size >= 3 && data[0] == 'P' && data[1] >= '1' && data[1] <= '6' &&
        (data[2] == ' ' || data[2] == '\n' || data[2] == '\r' || data[2] == '\t' || data[2] == '#'))
      return pnmHeader(b, name);
    if (starts("RIFF", 4) && size >= 12 && std::memcmp(data + 8, "WEBP", 4) == 0) return webpHeader(b, name);
  } catch (const HeaderCut&) {
    if (!whole && needMore) {
      *needMore = true;
      return {};
    }
    throw Error(name, "", "", "the image header is cut short (truncated file)");
  }
  if (!whole && needMore && size < 12) {
    *needMore = true;
    return {};
  }
  throw Error(name, "", "", "is not an image this program reads (JPEG, PNG, BMP, TIFF, PNM or WebP)");
}

ImageHeader readImageFileHeader(const std::filesystem::path& path) {
  // Most headers sit in the first kilobytes: the first 16 KB are read (a dataset's images are all
  // checked when it is opened), then up to 256 KB; a JPEG's frame header may follow large
  // metadata, a TIFF directory may sit at the end of the file: then the whole file is read.
  const std::string name = path.string();
  {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd >= 0) {
      struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
      } closer{fd};
      std::vector<unsigned char> head;
      std::size_t got = 0;
      bool eof = false;
      for (std::size_t want : {std::size_t{16} * 1024, std::size_t{256} * 1024}) {
        head.resize(want);
        while (got < want) {
          const ssize_t n = ::read(fd, head.data() + got, want - got);
          if (n < 0 && errno == EINTR) continue;
          if (n <= 0) {
            eof = true;
            break;
          }
          got += static_cast<std::size_t>(n);
        }
        bool needMore = false;
        const ImageHeader h = readImageHeader(head.data(), got, name, eof, &needMore);
        if (!needMore) return h;
        if (eof) break;
      }
    }
  }
  const std::string bytes = readFileBytes(path, kMaxImageFileBytes);
  return readImageHeader(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), name);
}

cv::Mat decodeColourImage(const unsigned char* data, std::size_t size, const std::string& name,
                          const ImageReadOptions& options) {
  const ImageHeader header = readImageHeader(data, size, name);
  if (header.width < options.minWidth || header.height < options.minHeight)
    throw Error(name, "", "", "is " + std::to_string(header.width) + "x" + std::to_string(header.height) +
                                  " pixels, too small (at least " + std::to_string(options.minWidth) + "x" +
                                  std::to_string(options.minHeight) + ")");
  cv::Mat image;
  if (header.format == "JPEG") {
    // A complete JPEG ends with the EOI marker (possibly followed by padding).
    std::size_t end = size;
    while (end > 2 && (data[end - 1] == 0x00 || data[end - 1] == 0x0A || data[end - 1] == 0x0D)) --end;
    if (end < 2 || data[end - 2] != 0xFF || data[end - 1] != 0xD9)
      throw Error(name, "", "", "JPEG data is truncated (no end marker)");
    bool cmyk = false;
    JpegErrors errors;
    const std::string problem = decodeJpeg(data, size, image, cmyk, errors);
    if (!problem.empty()) throw Error(name, "", "", "JPEG data is corrupt (" + problem + ")");
    if (!cmyk) return image;
  } else if (header.format == "PNG") {
    PngState state;
    const std::string problem = decodePng(data, size, image, state);
    if (!problem.empty()) throw Error(name, "", "", "PNG data is corrupt (" + problem + ")");
    return image;
  }
  // Other formats (and CMYK JPEGs, whose data was checked above) through OpenCV.
  image = decodeImageWithOpenCv(data, size, name, header.format);
  if (image.empty()) throw Error(name, "", "", "cannot be decoded as a " + header.format + " image");
  if (image.cols != header.width || image.rows != header.height)
    throw Error(name, "", "size", "decodes to " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                                      " pixels but its header declares " + std::to_string(header.width) + "x" +
                                      std::to_string(header.height));
  return image;
}

cv::Mat decodeColourImage(const std::vector<unsigned char>& bytes, const std::string& name, const ImageReadOptions& options) {
  return decodeColourImage(bytes.data(), bytes.size(), name, options);
}

cv::Mat readColourImage(const std::filesystem::path& path, const ImageReadOptions& options) {
  const std::string bytes = readFileBytes(path, kMaxImageFileBytes);
  return decodeColourImage(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), path.string(), options);
}

}  // namespace mvreid
