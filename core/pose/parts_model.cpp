#include "pose/parts_model.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>

#include "pose/mat5_structure.hpp"
#include "pose/matio_library.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

// Integer-valued numbers without decimals in messages ("index 9", not "index 9.000000").
std::string number(double x) {
  if (x == std::floor(x) && std::abs(x) < 1e15) return std::to_string(static_cast<long long>(x));
  std::ostringstream s;
  s << x;
  return s.str();
}

class Reader {
public:
  Reader(std::string file, const MatioLibrary& matio) : file_(std::move(file)), matio_(matio) {}

  [[noreturn]] void fail(const std::string& field, const std::string& message) const {
    throw Error(file_, "", field, message);
  }

  static std::size_t count(const matvar_t* v) {
    std::size_t n = 1;
    for (int i = 0; i < v->rank; ++i) n *= v->dims[i];
    return n;
  }

  static std::string shape(const matvar_t* v) {
    std::ostringstream s;
    for (int i = 0; i < v->rank; ++i) s << (i ? "x" : "") << v->dims[i];
    return s.str();
  }

  // A field of element `index` of a struct (array); throws naming the path if absent.
  matvar_t* field(matvar_t* s, const char* name, std::size_t index, const std::string& path) const {
    if (!s || s->class_type != MAT_C_STRUCT) fail(path, "is not a struct");
    if (index >= count(s)) fail(path, "has no element " + std::to_string(index + 1));
    matvar_t* f = matio_.structField(s, name, index);
    if (!f) fail(path + "." + name, "is missing");
    return f;
  }

  // All elements of a numeric array as doubles (column-major, as stored).
  std::vector<double> numbers(const matvar_t* v, const std::string& path) const {
    if (!v) fail(path, "is missing");
    if (v->isComplex) fail(path, "is complex, expected a real array");
    const std::size_t n = count(v);
    if (n > 0 && !v->data) fail(path, "has no data (truncated file?)");
    std::vector<double> out(n);
    auto copy = [&](auto* p) {
      for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<double>(p[i]);
    };
    switch (v->class_type) {
      case MAT_C_DOUBLE: copy(static_cast<const double*>(v->data)); break;
      case MAT_C_SINGLE: copy(static_cast<const float*>(v->data)); break;
      case MAT_C_INT8: copy(static_cast<const int8_t*>(v->data)); break;
      case MAT_C_UINT8: copy(static_cast<const uint8_t*>(v->data)); break;
      case MAT_C_INT16: copy(static_cast<const int16_t*>(v->data)); break;
      case MAT_C_UINT16: copy(static_cast<const uint16_t*>(v->data)); break;
      case MAT_C_INT32: copy(static_cast<const int32_t*>(v->data)); break;
      case MAT_C_UINT32: copy(static_cast<const uint32_t*>(v->data)); break;
      case MAT_C_INT64: copy(static_cast<const int64_t*>(v->data)); break;
      case MAT_C_UINT64: copy(static_cast<const uint64_t*>(v->data)); break;
      default: fail(path, "is not a numeric array");
    }
    for (double x : out)
      if (!std::isfinite(x)) fail(path, "contains a non-finite value");
    return out;
  }

  double scalar(const matvar_t* v, const std::string& path) const {
    const auto x = numbers(v, path);
    if (x.size() != 1) fail(path, "expected a scalar, got " + shape(v));
    return x[0];
  }

  int integer(const matvar_t* v, const std::string& path) const {
    const double x = scalar(v, path);
    if (x != std::floor(x)) fail(path, "expected an integer, got " + std::to_string(x));
    return toInt(x, path);
  }

  // A number converted to int (truncated) once it is known to fit: the model's sizes and offsets
  // are small, and converting a value an int cannot hold is undefined.
  int toInt(double x, const std::string& path) const {
    if (std::abs(x) > kLargestInteger) fail(path, number(x) + " is beyond " + number(kLargestInteger) + " in size");
    return static_cast<int>(x);
  }
  static constexpr double kLargestInteger = 1e9;

  // 1-based indices in the file -> 0-based, each checked against [1, limit].
  std::vector<int> indices(const matvar_t* v, std::size_t limit, const std::string& path) const {
    std::vector<int> out;
    for (double x : numbers(v, path)) {
      if (x != std::floor(x) || x < 1 || x > static_cast<double>(limit))
        fail(path, "index " + number(x) + " outside 1.." + std::to_string(limit));
      out.push_back(static_cast<int>(x) - 1);
    }
    return out;
  }

  const std::string& file() const { return file_; }

private:
  std::string file_;
  const MatioLibrary& matio_;
};

// The parts whose parent chain starting at `start` comes back to itself ("2 -> 3 -> 2",
// 1-based as in the file), or "" when the chain ends at the root or leaves the table.
// Parents are 0-based with -1 for the root.
std::string parentLoop(const std::vector<int>& parents, std::size_t start) {
  std::vector<int> seen(parents.size(), -1);
  std::vector<std::size_t> chain;
  for (std::size_t k = start;;) {
    if (seen[k] >= 0) {
      std::string s;
      for (std::size_t i = static_cast<std::size_t>(seen[k]); i < chain.size(); ++i) s += std::to_string(chain[i] + 1) + " -> ";
      return s + std::to_string(k + 1);
    }
    seen[k] = static_cast<int>(chain.size());
    chain.push_back(k);
    const int p = parents[k];
    if (p < 0 || p >= static_cast<int>(parents.size())) return "";
    k = static_cast<std::size_t>(p);
  }
}

}  // namespace

PartsModel readPartsModel(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(file, "", "", "cannot open: no such file");
  if (!isMat5File(path)) throw Error(file, "", "", "not a MATLAB .mat file (a MATLAB 5 header is expected, as -v6/-v7 write)");
  const MatioLibrary& matio = matioLibrary(file);
  Reader r(file, matio);
  clearMatioMessage();
  std::unique_ptr<mat_t, decltype(matio.close)> mat(matio.open(path.c_str(), MAT_ACC_RDONLY), matio.close);
  if (!mat) r.fail("", "not a MATLAB .mat file");
  // Named after the variable we need: a cut file cannot be trusted to hold it whole.
  if (const std::string bad = mat5StructureProblem(path); !bad.empty()) r.fail("model", "the file " + bad);
  std::unique_ptr<matvar_t, decltype(matio.varFree)> modelVar(matio.varRead(mat.get(), "model"), matio.varFree);
  if (!modelVar) {
    r.fail("model", matioMessage().empty() ? "is missing or unreadable (truncated file?)"
                                           : "unreadable: " + matioMessage());
  }
  matvar_t* m = modelVar.get();
  if (m->class_type != MAT_C_STRUCT || Reader::count(m) != 1) r.fail("model", "expected a 1x1 struct");

  PartsModel model;
  model.source = path.string();

  // bias(i).w
  {
    matvar_t* bias = r.field(m, "bias", 0, "model");
    if (bias->class_type != MAT_C_STRUCT) r.fail("model.bias", "expected a struct array");
    const std::size_t n = Reader::count(bias);
    for (std::size_t i = 0; i < n; ++i) {
      const std::string p = "model.bias(" + std::to_string(i + 1) + ")";
      model.biases.push_back(r.scalar(r.field(bias, "w", i, p), p + ".w"));
    }
  }
  // filters(i).w: sizy x sizx x 32, column-major
  {
    matvar_t* filters = r.field(m, "filters", 0, "model");
    if (filters->class_type != MAT_C_STRUCT) r.fail("model.filters", "expected a struct array");
    const std::size_t n = Reader::count(filters);
    for (std::size_t i = 0; i < n; ++i) {
      const std::string p = "model.filters(" + std::to_string(i + 1) + ").w";
      matvar_t* w = r.field(filters, "w", i, p.substr(0, p.size() - 2));
      if (w->rank != 3 || w->dims[2] != kFeatureDims)
        r.fail(p, "expected sizy x sizx x " + std::to_string(kFeatureDims) + ", got " + Reader::shape(w));
      const auto v = r.numbers(w, p);
      PartsFilter f;
      f.sizy = static_cast<int>(w->dims[0]);
      f.sizx = static_cast<int>(w->dims[1]);
      if (f.sizy < 1 || f.sizx < 1) r.fail(p, "is empty");
      f.w.resize(v.size());
      for (int c = 0; c < kFeatureDims; ++c)
        for (int x = 0; x < f.sizx; ++x)
          for (int y = 0; y < f.sizy; ++y)
            f.w[(static_cast<std::size_t>(y) * f.sizx + x) * kFeatureDims + c] =
                static_cast<float>(v[(static_cast<std::size_t>(c) * f.sizx + x) * f.sizy + y]);
      model.filters.push_back(std::move(f));
    }
  }
  // defs(i).w (1x4), defs(i).anchor (1x3)
  {
    matvar_t* defs = r.field(m, "defs", 0, "model");
    const std::size_t n = defs->class_type == MAT_C_STRUCT ? Reader::count(defs) : 0;
    if (defs->class_type != MAT_C_STRUCT && Reader::count(defs) != 0)
      r.fail("model.defs", "expected a struct array");
    for (std::size_t i = 0; i < n; ++i) {
      const std::string p = "model.defs(" + std::to_string(i + 1) + ")";
      const auto w = r.numbers(r.field(defs, "w", i, p), p + ".w");
      if (w.size() != 4) r.fail(p + ".w", "expected 4 deformation weights, got " + std::to_string(w.size()));
      const auto a = r.numbers(r.field(defs, "anchor", i, p), p + ".anchor");
      if (a.size() != 3) r.fail(p + ".anchor", "expected [x y ds], got " + std::to_string(a.size()) + " values");
      for (double x : a)
        if (x != std::floor(x)) r.fail(p + ".anchor", "expected integers");
      PartsDeformation d;
      std::copy(w.begin(), w.end(), d.w.begin());
      d.anchorX = r.toInt(a[0], p + ".anchor");
      d.anchorY = r.toInt(a[1], p + ".anchor");
      d.anchorScale = r.toInt(a[2], p + ".anchor");
      if (d.anchorScale < 0) r.fail(p + ".anchor", "negative scale offset");
      model.defs.push_back(d);
    }
  }
  // components{c}(k).{biasid, filterid, defid, parent}
  {
    matvar_t* comps = r.field(m, "components", 0, "model");
    if (comps->class_type != MAT_C_CELL) r.fail("model.components", "expected a cell array");
    const std::size_t nc = Reader::count(comps);
    if (nc == 0) r.fail("model.components", "is empty");
    for (std::size_t c = 0; c < nc; ++c) {
      const std::string cp = "model.components{" + std::to_string(c + 1) + "}";
      matvar_t* parts = matio.cell(comps, static_cast<int>(c));
      if (!parts || parts->class_type != MAT_C_STRUCT) r.fail(cp, "expected a struct array of parts");
      const std::size_t np = Reader::count(parts);
      if (np == 0) r.fail(cp, "has no parts");
      // A loop in the tree is reported as such (before the order check, whose message would
      // only say that a parent comes later).
      {
        std::vector<int> parents(np);
        for (std::size_t k = 0; k < np; ++k) {
          const std::string p = cp + "(" + std::to_string(k + 1) + ")";
          parents[k] = r.integer(r.field(parts, "parent", k, p), p + ".parent") - 1;
        }
        if (parents[0] != -1) r.fail(cp + "(1).parent", "the first part must be the root (parent 0)");
        for (std::size_t k = 0; k < np; ++k) {
          const std::string loop = parentLoop(parents, k);
          if (!loop.empty())
            r.fail(cp + "(" + std::to_string(k + 1) + ").parent", "the tree has a cycle (parent chain " + loop + ")");
        }
      }
      std::vector<PartsModelPart> comp;
      for (std::size_t k = 0; k < np; ++k) {
        const std::string p = cp + "(" + std::to_string(k + 1) + ")";
        PartsModelPart part;
        part.filterIds = r.indices(r.field(parts, "filterid", k, p), model.filters.size(), p + ".filterid");
        if (part.filterIds.empty()) r.fail(p + ".filterid", "is empty");
        const int K = part.mixtures();
        const int parent = r.integer(r.field(parts, "parent", k, p), p + ".parent");
        if (k == 0) {
          if (parent != 0) r.fail(p + ".parent", "the first part must be the root (parent 0)");
        } else if (parent < 1 || parent > static_cast<int>(k)) {
          r.fail(p + ".parent", "expected a part before this one (1.." + std::to_string(k) + "), got " +
                                    std::to_string(parent));
        }
        part.parent = parent - 1;
        matvar_t* b = r.field(parts, "biasid", k, p);
        matvar_t* d = r.field(parts, "defid", k, p);
        if (k == 0) {
          part.biasIds = r.indices(b, model.biases.size(), p + ".biasid");
          if (!(part.biasIds.size() == 1 || static_cast<int>(part.biasIds.size()) == K))
            r.fail(p + ".biasid", "expected 1 or " + std::to_string(K) + " root biases, got " + Reader::shape(b));
        } else {
          const int L = comp[part.parent].mixtures();
          part.parentMixtures = L;
          // Pair tables L x K (column-major in the file, 0 = pair not allowed). An older
          // layout has one deformation per own mixture (1 x K), shared by all parent mixtures.
          auto table = [&](matvar_t* v, std::size_t limit, const std::string& path, bool allowRow) {
            const auto x = r.numbers(v, path);
            const bool full = v->rank == 2 && static_cast<int>(v->dims[0]) == L && static_cast<int>(v->dims[1]) == K;
            const bool row = allowRow && static_cast<int>(x.size()) == K && (v->rank == 2 && (v->dims[0] == 1 || v->dims[1] == 1));
            if (!full && !row)
              r.fail(path, "expected " + std::to_string(L) + "x" + std::to_string(K) +
                               " (parent x own mixtures), got " + Reader::shape(v));
            std::vector<int> out(static_cast<std::size_t>(L) * K);
            for (int l = 0; l < L; ++l)
              for (int kk = 0; kk < K; ++kk) {
                const double id = full && !(row && L == 1) ? x[static_cast<std::size_t>(kk) * L + l] : x[kk];
                if (id != std::floor(id) || id < 0 || id > static_cast<double>(limit))
                  r.fail(path, "index " + number(id) + " outside 0.." + std::to_string(limit));
                out[static_cast<std::size_t>(l) * K + kk] = static_cast<int>(id) - 1;
              }
            return out;
          };
          part.biasIds = table(b, model.biases.size(), p + ".biasid", false);
          part.defIds = table(d, model.defs.size(), p + ".defid", true);
          for (std::size_t i = 0; i < part.biasIds.size(); ++i)
            if ((part.biasIds[i] < 0) != (part.defIds[i] < 0))
              r.fail(p + ".defid", "allowed mixture pairs differ from those of biasid");
        }
        comp.push_back(std::move(part));
      }
      model.components.push_back(std::move(comp));
    }
  }
  {
    const auto ms = r.numbers(r.field(m, "maxsize", 0, "model"), "model.maxsize");
    if (ms.size() != 2) r.fail("model.maxsize", "expected [rows cols]");
    model.maxsizeY = r.toInt(ms[0], "model.maxsize");
    model.maxsizeX = r.toInt(ms[1], "model.maxsize");
    model.interval = r.integer(r.field(m, "interval", 0, "model"), "model.interval");
    model.sbin = r.integer(r.field(m, "sbin", 0, "model"), "model.sbin");
    model.thresh = r.scalar(r.field(m, "thresh", 0, "model"), "model.thresh");
  }
  try {
    validatePartsModel(model);
  } catch (const Error& e) {
    throw e.inFile(path.string());
  }
  return model;
}

void validatePartsModel(const PartsModel& model) {
  auto fail = [&](const std::string& field, const std::string& msg) { throw Error(model.source, "", field, msg); };
  // Bounds far above the published models (interval 5, sbin 4 or 8, 5x5 filters, anchors within 7
  // cells, no scale offset): the detector sizes its pyramid, padding and shifts by these numbers,
  // so a hostile file must be refused here rather than at detection time.
  auto within = [&](int v, int lo, int hi, const std::string& field) {
    if (v < lo || v > hi) fail(field, "must be from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " + std::to_string(v));
  };
  within(model.interval, 1, 50, "model.interval");
  within(model.sbin, 2, 64, "model.sbin");
  within(model.maxsizeY, 1, 64, "model.maxsize");
  within(model.maxsizeX, 1, 64, "model.maxsize");
  for (std::size_t f = 0; f < model.filters.size(); ++f) {
    within(model.filters[f].sizy, 1, 64, "model.filters(" + std::to_string(f + 1) + ").w");
    within(model.filters[f].sizx, 1, 64, "model.filters(" + std::to_string(f + 1) + ").w");
  }
  for (std::size_t d = 0; d < model.defs.size(); ++d) {
    const std::string field = "model.defs(" + std::to_string(d + 1) + ").anchor";
    within(model.defs[d].anchorX, -256, 256, field);
    within(model.defs[d].anchorY, -256, 256, field);
    within(model.defs[d].anchorScale, 0, 8, field);
  }
  if (model.components.empty()) fail("model.components", "is empty");
  for (std::size_t c = 0; c < model.components.size(); ++c) {
    const auto& comp = model.components[c];
    std::vector<int> parents;
    for (const auto& part : comp) parents.push_back(part.parent);
    for (std::size_t k = 0; k < comp.size(); ++k) {
      const std::string loop = parentLoop(parents, k);
      if (!loop.empty())
        fail("model.components{" + std::to_string(c + 1) + "}(" + std::to_string(k + 1) + ").parent",
             "the tree has a cycle (parent chain " + loop + ")");
    }
    for (std::size_t k = 0; k < comp.size(); ++k) {
      const auto& part = comp[k];
      const std::string p = "model.components{" + std::to_string(c + 1) + "}(" + std::to_string(k + 1) + ")";
      const int K = part.mixtures();
      if (K == 0) fail(p + ".filterid", "is empty");
      for (int id : part.filterIds)
        if (id < 0 || id >= static_cast<int>(model.filters.size())) fail(p + ".filterid", "index out of range");
      const auto& f0 = model.filters[part.filterIds[0]];
      for (int id : part.filterIds)
        if (model.filters[id].sizx != f0.sizx || model.filters[id].sizy != f0.sizy)
          fail(p + ".filterid", "mixtures of one part must have filters of one size");
      for (int id : part.biasIds)
        if (id >= static_cast<int>(model.biases.size())) fail(p + ".biasid", "index out of range");
      if (k == 0) {
        if (part.parent != -1) fail(p + ".parent", "the first part must be the root");
        if (!(part.biasIds.size() == 1 || static_cast<int>(part.biasIds.size()) == K))
          fail(p + ".biasid", "expected 1 or " + std::to_string(K) + " root biases");
        for (int id : part.biasIds)
          if (id < 0) fail(p + ".biasid", "index out of range");
        continue;
      }
      if (part.parent < 0 || part.parent >= static_cast<int>(k)) fail(p + ".parent", "must precede the part");
      const int L = comp[part.parent].mixtures();
      const std::size_t pairs = static_cast<std::size_t>(L) * K;
      if (part.parentMixtures != L || part.defIds.size() != pairs || part.biasIds.size() != pairs)
        fail(p + ".defid", "expected " + std::to_string(L) + "x" + std::to_string(K) + " mixture pairs");
      int ds = -1;
      for (int d : part.defIds) {
        if (d >= static_cast<int>(model.defs.size())) fail(p + ".defid", "index out of range");
        if (d < 0) continue;
        if (ds >= 0 && model.defs[d].anchorScale != ds) fail(p + ".defid", "mixture pairs of one part must share the scale offset");
        ds = model.defs[d].anchorScale;
        if (model.defs[d].w[0] == 0.0 || model.defs[d].w[2] == 0.0)
          fail("model.defs(" + std::to_string(d + 1) + ").w", "quadratic deformation weights must be non-zero");
      }
      for (int l = 0; l < L; ++l) {
        bool any = false;
        for (int kk = 0; kk < K; ++kk) any = any || part.defIds[static_cast<std::size_t>(l) * K + kk] >= 0;
        if (!any) fail(p + ".defid", "parent mixture " + std::to_string(l + 1) + " allows no mixture of this part");
      }
    }
  }
}

}  // namespace mvreid
