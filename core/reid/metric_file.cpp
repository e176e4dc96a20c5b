#include "reid/metric_file.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

#include "util/error.hpp"
#include "util/json_file.hpp"
#include "util/limits.hpp"

namespace mvreid {

namespace {

constexpr const char* kFormat = "mvreid-metric";
constexpr const char* kEncoding = "float32-le-base64";
constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

std::string base64(const unsigned char* data, std::size_t size) {
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (std::size_t i = 0; i < size; i += 3) {
    const std::uint32_t a = data[i], b = i + 1 < size ? data[i + 1] : 0u, c = i + 2 < size ? data[i + 2] : 0u;
    const std::uint32_t v = (a << 16) | (b << 8) | c;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < size ? kAlphabet[(v >> 6) & 63] : '=';
    out += i + 2 < size ? kAlphabet[v & 63] : '=';
  }
  return out;
}

// Decodes base64 (no line breaks); false on a character outside the alphabet or a bad length.
bool unbase64(const std::string& text, std::vector<unsigned char>& out) {
  if (text.size() % 4 != 0) return false;
  int value[256];
  for (int& v : value) v = -1;
  for (int i = 0; i < 64; ++i) value[static_cast<unsigned char>(kAlphabet[i])] = i;
  out.clear();
  out.reserve(text.size() / 4 * 3);
  for (std::size_t i = 0; i < text.size(); i += 4) {
    int v[4];
    int pad = 0;
    for (int k = 0; k < 4; ++k) {
      const unsigned char ch = static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]);
      if (ch == '=' && i + 4 == text.size() && k >= 2) {
        v[k] = 0;
        ++pad;
        continue;
      }
      if (pad || value[ch] < 0) return false;
      v[k] = value[ch];
    }
    const std::uint32_t w = (static_cast<std::uint32_t>(v[0]) << 18) | (static_cast<std::uint32_t>(v[1]) << 12) |
                            (static_cast<std::uint32_t>(v[2]) << 6) | static_cast<std::uint32_t>(v[3]);
    out.push_back(static_cast<unsigned char>(w >> 16));
    if (pad < 2) out.push_back(static_cast<unsigned char>((w >> 8) & 255));
    if (pad < 1) out.push_back(static_cast<unsigned char>(w & 255));
  }
  return true;
}

std::string encodeFloats(const float* values, std::size_t count) {
  std::vector<unsigned char> bytes(count * 4);
  for (std::size_t i = 0; i < count; ++i) {
    std::uint32_t u;
    std::memcpy(&u, &values[i], 4);
    for (int b = 0; b < 4; ++b) bytes[i * 4 + static_cast<std::size_t>(b)] = static_cast<unsigned char>(u >> (8 * b));
  }
  return base64(bytes.data(), bytes.size());
}

std::vector<float> decodeFloats(const JsonReader& r, const nlohmann::json& j, const std::string& field,
                                std::size_t expected) {
  const std::string text = r.string(j, field);
  std::vector<unsigned char> bytes;
  if (!unbase64(text, bytes)) r.fail(field, "not base64");
  if (bytes.size() != expected * 4)
    r.fail(field, "holds " + std::to_string(bytes.size() / 4) + " numbers, expected " + std::to_string(expected));
  std::vector<float> out(expected);
  for (std::size_t i = 0; i < expected; ++i) {
    std::uint32_t u = 0;
    for (int b = 0; b < 4; ++b) u |= static_cast<std::uint32_t>(bytes[i * 4 + static_cast<std::size_t>(b)]) << (8 * b);
    std::memcpy(&out[i], &u, 4);
    if (!std::isfinite(out[i])) r.fail(field, "holds a value that is not finite");
  }
  return out;
}

}  // namespace

MetricDescriptor stripeMetricDescriptor(const StripeDescriptorOptions& o) {
  MetricDescriptor d;
  d.name = "stripe";
  d.length = stripeDescriptorLength(o);
  d.parameters = {{"width", o.width},
                  {"height", o.height},
                  {"window", o.window},
                  {"stride", o.stride},
                  {"scales", o.scales},
                  {"hsv_bins", o.hsvBins},
                  {"siltp_tau", o.siltpTau},
                  {"siltp_radii", o.siltpRadii},
                  {"illumination", std::string(illuminationName(o.illumination))},
                  {"retinex_sigmas", o.retinexSigmas},
                  {"retinex_clip", o.retinexClip}};
  return d;
}

StripeDescriptorOptions stripeOptionsFromMetric(const MetricDescriptor& d, const std::string& file) {
  const JsonReader r(file);
  if (d.name != "stripe") r.fail("descriptor.name", "expected \"stripe\", found \"" + d.name + "\"");
  const nlohmann::json& p = d.parameters;
  auto field = [](const std::string& f) { return "descriptor.parameters." + f; };
  auto integer = [&](const std::string& f) {
    if (!p.contains(f)) r.fail(field(f), "missing");
    if (!p[f].is_number_integer()) r.fail(field(f), "expected an integer");
    return p[f].get<int>();
  };
  auto number = [&](const std::string& f) {
    if (!p.contains(f)) r.fail(field(f), "missing");
    if (!p[f].is_number()) r.fail(field(f), "expected a number");
    return p[f].get<double>();
  };
  StripeDescriptorOptions o;
  o.width = integer("width");
  o.height = integer("height");
  o.window = integer("window");
  o.stride = integer("stride");
  o.scales = integer("scales");
  o.hsvBins = integer("hsv_bins");
  o.siltpTau = number("siltp_tau");
  if (!p.contains("siltp_radii") || !p["siltp_radii"].is_array()) r.fail(field("siltp_radii"), "expected an array");
  o.siltpRadii.clear();
  for (const auto& v : p["siltp_radii"]) {
    if (!v.is_number_integer()) r.fail(field("siltp_radii"), "expected integers");
    o.siltpRadii.push_back(v.get<int>());
  }
  if (!p.contains("illumination") || !p["illumination"].is_string()) r.fail(field("illumination"), "expected a string");
  const auto ill = parseIllumination(p["illumination"].get<std::string>());
  if (!ill) r.fail(field("illumination"), "expected \"none\" or \"retinex\"");
  o.illumination = *ill;
  if (!p.contains("retinex_sigmas") || !p["retinex_sigmas"].is_array()) r.fail(field("retinex_sigmas"), "expected an array");
  o.retinexSigmas.clear();
  for (const auto& v : p["retinex_sigmas"]) {
    if (!v.is_number()) r.fail(field("retinex_sigmas"), "expected numbers");
    o.retinexSigmas.push_back(v.get<double>());
  }
  o.retinexClip = number("retinex_clip");
  try {
    checkStripeDescriptorOptions(o);
  } catch (const Error& e) {
    throw Error(file, "", field(e.field()), e.reason());
  }
  if (stripeDescriptorLength(o) != d.length)
    r.fail("descriptor.length", std::to_string(d.length) + " does not match the parameters (" +
                                    std::to_string(stripeDescriptorLength(o)) + ")");
  return o;
}

nlohmann::json metricFileJson(const MetricFile& f) {
  const LearnedMetric& m = f.metric;
  // Row-major projection: row i holds dimension i's weights of every output.
  std::vector<float> rows(static_cast<std::size_t>(m.projection.size()));
  for (Eigen::Index i = 0; i < m.projection.rows(); ++i)
    for (Eigen::Index c = 0; c < m.projection.cols(); ++c)
      rows[static_cast<std::size_t>(i * m.projection.cols() + c)] = m.projection(i, c);
  nlohmann::json training = f.training;
  training["set"] = f.trainingSet;
  training["images"] = m.examples;
  training["identities"] = m.identities;
  training["intra_pairs"] = m.intraPairs;
  training["extra_pairs"] = m.extraPairs;
  training["subspace_dimension"] = m.subspaceDimension;
  training["ridge"] = m.ridge;
  training["intra_covariance_singular"] = m.intraSingular;
  return {{"format", kFormat},
          {"version", kMetricFileVersion},
          {"metric", std::string(metricKindName(m.kind))},
          {"descriptor", {{"name", f.descriptor.name}, {"length", f.descriptor.length}, {"parameters", f.descriptor.parameters}}},
          {"training", training},
          {"input_dimension", m.inputDimension()},
          {"dimension", m.dimension()},
          {"eigenvalues", m.eigenvalues},
          {"encoding", kEncoding},
          {"mean", encodeFloats(m.mean.data(), static_cast<std::size_t>(m.mean.size()))},
          {"projection", encodeFloats(rows.data(), rows.size())}};
}

MetricFile metricFileFromJson(const nlohmann::json& j, const std::string& file) {
  const JsonReader r(file);
  if (!j.is_object()) r.fail("", "expected a JSON object (a metric file of mvreid reid-train)");
  if (r.string(j, "format") != kFormat) r.fail("format", "expected \"" + std::string(kFormat) + "\"");
  const int version = r.integer(j, "version");
  if (version != kMetricFileVersion)
    r.fail("version", "version " + std::to_string(version) + " is not read by this program (it reads version " +
                          std::to_string(kMetricFileVersion) + ")");
  MetricFile f;
  const auto kind = parseMetricKind(r.string(j, "metric"));
  if (!kind) r.fail("metric", "expected \"xqda\" or \"kissme\"");
  f.metric.kind = *kind;
  const nlohmann::json& d = r.require(j, "descriptor");
  f.descriptor.name = r.withItem("").string(d, "name");
  f.descriptor.length = r.integer(d, "length");
  if (f.descriptor.length < 1) r.fail("descriptor.length", "expected a positive length");
  const nlohmann::json& params = r.require(d, "parameters");
  if (!params.is_object()) r.fail("descriptor.parameters", "expected an object");
  f.descriptor.parameters = params;
  const int input = r.integer(j, "input_dimension");
  if (input != f.descriptor.length)
    r.fail("input_dimension", std::to_string(input) + " differs from descriptor.length " +
                                  std::to_string(f.descriptor.length));
  const int dim = r.integer(j, "dimension");
  if (dim < 1 || dim > input) r.fail("dimension", "expected 1 to input_dimension (" + std::to_string(input) + ")");
  if (r.string(j, "encoding") != kEncoding) r.fail("encoding", "expected \"" + std::string(kEncoding) + "\"");
  for (double e : r.vector(j, "eigenvalues")) f.metric.eigenvalues.push_back(e);
  const std::vector<float> mean = decodeFloats(r, j, "mean", static_cast<std::size_t>(input));
  const std::vector<float> proj =
      decodeFloats(r, j, "projection", static_cast<std::size_t>(input) * static_cast<std::size_t>(dim));
  f.metric.mean = Eigen::Map<const Eigen::VectorXf>(mean.data(), input);
  f.metric.projection.resize(input, dim);
  for (int i = 0; i < input; ++i)
    for (int c = 0; c < dim; ++c)
      f.metric.projection(i, c) = proj[static_cast<std::size_t>(i) * static_cast<std::size_t>(dim) + static_cast<std::size_t>(c)];
  if (j.contains("training") && j["training"].is_object()) {
    f.training = j["training"];
    const nlohmann::json& t = f.training;
    f.trainingSet = r.string(t, "set", "");
    f.metric.examples = r.integer(t, "images", 0);
    f.metric.identities = r.integer(t, "identities", 0);
    f.metric.subspaceDimension = r.integer(t, "subspace_dimension", 0);
    f.metric.ridge = r.number(t, "ridge", 0.0);
    f.metric.intraSingular = r.boolean(t, "intra_covariance_singular", false);
    if (t.contains("intra_pairs") && t["intra_pairs"].is_number_integer()) f.metric.intraPairs = t["intra_pairs"].get<long long>();
    if (t.contains("extra_pairs") && t["extra_pairs"].is_number_integer()) f.metric.extraPairs = t["extra_pairs"].get<long long>();
  }
  return f;
}

void writeMetricFile(const std::filesystem::path& path, const MetricFile& f) {
  const std::size_t bytes = static_cast<std::size_t>(f.metric.projection.size()) * 4 / 3 * 4;
  if (bytes > kMaxTextFileBytes * 9 / 10)
    throw Error(path.string(), "", "dimension",
                "a projection of " + std::to_string(f.metric.inputDimension()) + " x " +
                    std::to_string(f.metric.dimension()) + " would not fit a readable metric file; cap the dimension");
  writeJsonFileAtomic(path, metricFileJson(f), 1);
}

MetricFile readMetricFile(const std::filesystem::path& path) {
  return metricFileFromJson(readJsonFile(path), path.string());
}

void checkMetricDescriptor(const MetricFile& metric, const MetricDescriptor& used, const std::string& file) {
  const MetricDescriptor& mine = metric.descriptor;
  auto refuse = [&](const std::string& field, const std::string& trained, const std::string& given) {
    throw Error(file, "", "descriptor." + field,
                "the metric was trained on " + trained + ", this run describes with " + given);
  };
  if (mine.name != used.name) refuse("name", "\"" + mine.name + "\"", "\"" + used.name + "\"");
  for (const auto& [key, value] : mine.parameters.items()) {
    if (!used.parameters.contains(key)) refuse("parameters." + key, value.dump(), "no such parameter");
    if (used.parameters[key] != value) refuse("parameters." + key, value.dump(), used.parameters[key].dump());
  }
  for (const auto& [key, value] : used.parameters.items())
    if (!mine.parameters.contains(key)) refuse("parameters." + key, "no such parameter", value.dump());
  if (mine.length != used.length) refuse("length", std::to_string(mine.length), std::to_string(used.length));
}

}  // namespace mvreid
