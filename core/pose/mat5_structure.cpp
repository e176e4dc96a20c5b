#include "pose/mat5_structure.hpp"

#include <zlib.h>

#include <fstream>
#include <iterator>
#include <optional>
#include <string_view>
#include <vector>

namespace mvreid {
namespace {

// MATLAB 5 data types and array classes used below (MAT-File Format, tables 1-1 and 1-3).
enum : std::uint32_t { miINT8 = 1, miINT32 = 5, miUINT32 = 6, miMATRIX = 14, miCOMPRESSED = 15 };
enum : std::uint32_t { mxCELL = 1, mxSTRUCT = 2, mxOBJECT = 3, mxCHAR = 4, mxSPARSE = 5, mxUINT64 = 15 };

// Bytes per element of a data type, 0 when the type holds no plain array data.
std::uint32_t elementSize(std::uint32_t type) {
  switch (type) {
    case 1: case 2: case 16: return 1;    // int8, uint8, utf8
    case 3: case 4: case 17: return 2;    // int16, uint16, utf16
    case 5: case 6: case 7: case 18: return 4;  // int32, uint32, single, utf32
    case 9: case 12: case 13: return 8;   // double, int64, uint64
    default: return 0;
  }
}

struct Element {
  std::uint32_t type = 0;
  std::string_view data;
};

class Walker {
 public:
  Walker(bool swap, const Mat5Limits& limits) : swap_(swap), limits_(limits) {}

  std::uint32_t u32(std::string_view b, std::size_t at) const {
    const auto c = [&](std::size_t i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + i])); };
    return swap_ ? (c(0) << 24) | (c(1) << 16) | (c(2) << 8) | c(3) : c(0) | (c(1) << 8) | (c(2) << 16) | (c(3) << 24);
  }

  // Reads one sub-element of an array at `at` (either tag form) and moves past its padding.
  std::optional<Element> next(std::string_view b, std::size_t& at, const char* what) {
    if (b.size() - at < 8) return fail(std::string(what) + " is cut off inside its tag");
    const std::uint32_t first = u32(b, at);
    if (first >> 16) {  // small data element: size and type share the first word, data in the second
      const std::uint32_t n = first >> 16;
      if (n > 4) return fail(std::string(what) + " has a small-element size of " + std::to_string(n) + " bytes (at most 4)");
      Element e{first & 0xFFFF, b.substr(at + 4, n)};
      at += 8;
      return e;
    }
    const std::uint64_t n = u32(b, at + 4);
    if (n > b.size() - at - 8)
      return fail(std::string(what) + " declares " + std::to_string(n) + " bytes, only " +
                  std::to_string(b.size() - at - 8) + " follow");
    Element e{first, b.substr(at + 8, n)};
    at = static_cast<std::size_t>(std::min<std::uint64_t>(b.size(), (at + 8 + n + 7) / 8 * 8));
    return e;
  }

  // The contents of one miMATRIX element (without its tag); `used` is how many bytes its
  // sub-elements take. matio's compressing writer declares an upper bound rather than the
  // size (8 bytes too many for a char array) and its reader walks the sub-elements, so the
  // walk does the same: what follows an array starts where its last sub-element ends.
  bool matrix(std::string_view b, int depth, std::size_t& used) {
    used = 0;
    if (b.empty()) return true;  // an empty field or cell
    if (depth > limits_.maxDepth) return fail("nests arrays deeper than " + std::to_string(limits_.maxDepth) + " levels"), false;
    std::size_t at = 0;
    const auto flags = next(b, at, "an array's flags");
    if (!flags) return false;
    if (flags->type != miUINT32 || flags->data.size() != 8) return fail("has an array whose flags are not 2 uint32"), false;
    const std::uint32_t cls = u32(flags->data, 0) & 0xFF;
    const bool complex = (u32(flags->data, 0) & 0x0800) != 0;
    const std::uint64_t nzmax = u32(flags->data, 4);
    const auto dims = next(b, at, "an array's dimensions");
    if (!dims) return false;
    if (dims->type != miINT32 || dims->data.empty() || dims->data.size() % 4 != 0)
      return fail("has an array whose dimensions are not int32"), false;
    // Every element needs at least one byte of what follows, so more elements than bytes
    // cannot be genuine; the check also keeps the product from overflowing.
    const std::uint64_t room = b.size();
    std::uint64_t count = 1;
    for (std::size_t i = 0; i < dims->data.size(); i += 4) {
      const std::int32_t d = static_cast<std::int32_t>(u32(dims->data, i));
      if (d < 0) return fail("has an array with a negative dimension (" + std::to_string(d) + ")"), false;
      count *= static_cast<std::uint64_t>(d);
      if (count > room) return tooLarge(dims->data, room), false;
    }
    const auto name = next(b, at, "an array's name");
    if (!name) return false;
    if (name->type != miINT8) return fail("has an array whose name is not int8"), false;

    if (cls == mxCELL) return children(b, at, count, depth, used);
    if (cls == mxSTRUCT || cls == mxOBJECT) {
      if (cls == mxOBJECT && !next(b, at, "an object's class name")) return false;
      const auto length = next(b, at, "a struct's field-name length");
      if (!length) return false;
      if (length->type != miINT32 || length->data.size() != 4) return fail("has a struct without a field-name length"), false;
      const std::uint32_t len = u32(length->data, 0);
      const auto names = next(b, at, "a struct's field names");
      if (!names) return false;
      if (len == 0) {
        used = at;
        return names->data.empty() ? true : (fail("has struct field names of length 0"), false);
      }
      return children(b, at, count * (names->data.size() / len), depth, used);
    }
    if (cls == mxSPARSE) {
      if (nzmax > room) return fail("has a sparse array of " + std::to_string(nzmax) + " non-zeros in " + std::to_string(room) + " bytes"), false;
      for (const char* part : {"a sparse array's row indices", "a sparse array's column starts", "a sparse array's values"})
        if (!next(b, at, part)) return false;
      if (complex && !next(b, at, "a sparse array's imaginary values")) return false;
      used = at;
      return true;
    }
    if (cls < mxCHAR || cls > mxUINT64) return fail("has an array of unsupported class " + std::to_string(cls)), false;
    for (int part = 0; part < (complex ? 2 : 1); ++part) {
      const auto values = next(b, at, "an array's values");
      if (!values) return false;
      const std::uint32_t size = elementSize(values->type);
      if (size == 0) return fail("has array values of unknown type " + std::to_string(values->type)), false;
      // UTF-8/16 characters may take several units each; fixed-size numbers must match exactly.
      const bool variable = values->type >= 16;
      const std::uint64_t have = values->data.size() / size;
      if (variable ? have < count : have != count)
        return fail("has an array of " + std::to_string(count) + " elements with " + std::to_string(have) + " values"), false;
    }
    used = at;
    return true;
  }

  // Walks the top level of the file (after the 128-byte header).
  bool file(std::string_view bytes) {
    std::size_t at = 128;
    while (at < bytes.size()) {
      if (bytes.size() - at < 8)
        return fail("is truncated (" + std::to_string(bytes.size()) + " bytes end inside an element header)"), false;
      const std::uint32_t type = u32(bytes, at);
      const std::uint64_t size = u32(bytes, at + 4);
      const std::uint64_t end = at + 8 + size;
      if (end > bytes.size())
        return fail("is truncated (an element at byte " + std::to_string(at) + " needs " + std::to_string(end) +
                    " bytes, the file has " + std::to_string(bytes.size()) + ")"), false;
      const std::string_view body = bytes.substr(at + 8, size);
      std::size_t used = 0;
      if (type == miMATRIX && !matrix(body, 0, used)) return false;
      if (type == miCOMPRESSED && !compressed(body, at)) return false;
      at = static_cast<std::size_t>(type == miMATRIX ? (end + 7) / 8 * 8 : end);  // miMATRIX is padded to 8
    }
    return true;
  }

  const std::string& problem() const { return problem_; }

 private:
  bool children(std::string_view b, std::size_t at, std::uint64_t n, int depth, std::size_t& used) {
    if (n > (b.size() - at) / 8) return fail("declares " + std::to_string(n) + " sub-arrays in " + std::to_string(b.size() - at) + " bytes"), false;
    for (std::uint64_t i = 0; i < n; ++i) {
      if (!nested(b, at, depth + 1, "a sub-array")) return false;
    }
    used = at;
    return true;
  }

  // One miMATRIX element inside an array or a compressed variable, at `at`; moves past it.
  bool nested(std::string_view b, std::size_t& at, int depth, const char* what) {
    if (b.size() - at < 8) return fail(std::string(what) + " is cut off inside its tag"), false;
    const std::uint32_t type = u32(b, at);
    if (type != miMATRIX) return fail(std::string(what) + " has type " + std::to_string(type) + " (expected a matrix)"), false;
    const std::size_t rest = b.size() - at - 8;
    std::size_t used = 0;
    if (!matrix(b.substr(at + 8, std::min<std::uint64_t>(u32(b, at + 4), rest)), depth, used)) return false;
    at += 8 + used;
    return true;
  }

  bool compressed(std::string_view body, std::size_t at) {
    std::string out;
    z_stream z{};
    if (inflateInit(&z) != Z_OK) return fail("cannot be inflated (zlib)"), false;
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(body.data()));
    z.avail_in = static_cast<uInt>(body.size());
    int rc = Z_OK;
    char chunk[1 << 16];
    while (rc == Z_OK) {
      z.next_out = reinterpret_cast<Bytef*>(chunk);
      z.avail_out = sizeof chunk;
      rc = inflate(&z, Z_NO_FLUSH);
      out.append(chunk, sizeof chunk - z.avail_out);
      if (out.size() > limits_.maxInflatedBytes) {
        inflateEnd(&z);
        return fail("has a compressed variable at byte " + std::to_string(at) + " that inflates beyond " +
                    std::to_string(limits_.maxInflatedBytes >> 20) + " MiB"), false;
      }
      if (rc == Z_BUF_ERROR && z.avail_in == 0) break;
    }
    inflateEnd(&z);
    if (rc != Z_STREAM_END)
      return fail("has a corrupt compressed variable at byte " + std::to_string(at) +
                  (rc == Z_BUF_ERROR ? " (the stream ends early)" : " (zlib error " + std::to_string(rc) + ")")), false;
    std::size_t in = 0;
    return nested(out, in, 0, "a compressed variable");
  }

  void tooLarge(std::string_view dims, std::uint64_t room) {
    std::string shape;
    for (std::size_t i = 0; i < dims.size(); i += 4)
      shape += (i ? "x" : "") + std::to_string(static_cast<std::int32_t>(u32(dims, i)));
    fail("declares a " + shape + " array in " + std::to_string(room) + " bytes");
  }

  std::nullopt_t fail(std::string why) {
    if (problem_.empty()) problem_ = std::move(why);
    return std::nullopt;
  }

  bool swap_;
  Mat5Limits limits_;
  std::string problem_;
};

}  // namespace

namespace {

// The header's version and endian indicator: "MI" written as a 16-bit number reads "IM" in a
// little-endian file, and the version 0x0100 then reads 00 01.
enum class Mat5Order { None, Little, Big };

Mat5Order mat5Order(std::string_view header) {
  if (header.size() < 128) return Mat5Order::None;
  const std::string_view tail = header.substr(124, 4);
  if (tail == std::string_view("\x00\x01IM", 4)) return Mat5Order::Little;
  if (tail == std::string_view("\x01\x00MI", 4)) return Mat5Order::Big;
  return Mat5Order::None;
}

}  // namespace

bool isMat5File(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char header[128];
  if (!in.read(header, sizeof header)) return false;
  return mat5Order(std::string_view(header, sizeof header)) != Mat5Order::None;
}

std::string mat5StructureProblem(const std::filesystem::path& path, const Mat5Limits& limits) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const Mat5Order order = mat5Order(bytes);
  if (order == Mat5Order::None) return "is not a MATLAB 5 file (no version-5 header)";
  const bool swap = order == Mat5Order::Big;
  Walker w(swap, limits);
  w.file(bytes);
  return w.problem();
}

}  // namespace mvreid
