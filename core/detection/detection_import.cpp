#include "detection/detection_import.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <charconv>
#include <map>
#include <set>
#include <sstream>

#include "util/error.hpp"
#include "util/json_file.hpp"

namespace mvreid {
namespace fs = std::filesystem;
namespace {

// A frame number has at most 9 digits (it must fit an int); a longer run is not one.
constexpr long kNotAFrameNumber = -1;

// The last run of digits in a name: "cam01.0042" -> 42, "000042" -> 42 (a frame number is whole);
// kNotAFrameNumber when that run is longer than a frame number can be (never an earlier run).
std::optional<long> lastInteger(const std::string& name) {
  std::optional<long> last;
  for (std::size_t i = 0; i < name.size();) {
    if (!std::isdigit(static_cast<unsigned char>(name[i]))) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < name.size() && std::isdigit(static_cast<unsigned char>(name[j]))) ++j;
    // Leading zeros do not count ("000000000042" is 42).
    std::size_t k = i;
    while (k + 1 < j && name[k] == '0') ++k;
    last = j - k <= 9 ? std::stol(name.substr(k, j - k)) : kNotAFrameNumber;
    i = j;
  }
  return last;
}

// The frame number of a detection file (or row label) `name`, with the camera's id taken off its
// front first ("cam01_000042" is frame 42, "cam01_keypoints" has none). Throws Error naming
// `where` and `field` when there is none or it is too long.
long frameNumberOf(std::string name, const std::string& camera, const std::string& where, const std::string& item,
                   const std::string& field) {
  if (!camera.empty() && name.compare(0, camera.size(), camera) == 0) name = name.substr(camera.size());
  const auto frame = lastInteger(name);
  if (!frame) throw Error(where, item, field, "no frame number in \"" + name + "\"");
  if (*frame == kNotAFrameNumber)
    throw Error(where, item, field, "the frame number of \"" + name + "\" has more than 9 digits");
  return *frame;
}

// A number that is the whole cell, as C++ reads it ("3O5.2" is not 3).
std::optional<double> wholeCellNumber(const std::string& cell) {
  double value = 0;
  const char* end = cell.data() + cell.size();
  const char* begin = cell.data();
  if (begin != end && *begin == '+') ++begin;
  const auto [stop, error] = std::from_chars(begin, end, value);
  if (error != std::errc() || stop != end) return std::nullopt;
  return value;
}

// A COCO id: a whole number (1.5 is no image's id).
long long wholeId(const JsonReader& r, const Json& object, const std::string& field) {
  const double id = r.number(object, field);
  if (id != std::floor(id) || std::abs(id) > 9007199254740992.0)
    r.fail(field, "expected a whole number but got " + r.require(object, field).dump());
  return static_cast<long long>(id);
}

// Frame number -> frame-set, per camera.
class FrameMatcher {
public:
  FrameMatcher(const Dataset& dataset, double fps) : dataset_(dataset), byFrame_(dataset.cameras.size()) {
    for (std::size_t v = 0; v < dataset.cameras.size(); ++v) {
      bool named = !dataset.framesets.empty();
      for (const auto& f : dataset.framesets) {
        const auto it = f.images.find(dataset.cameras[v]);
        const auto n = it == f.images.end() ? std::nullopt : lastInteger(fs::path(it->second).stem().string());
        if (!n || *n == kNotAFrameNumber || byFrame_[v].count(*n)) {
          named = false;
          break;
        }
        byFrame_[v][*n] = f.index;
      }
      if (!named) byFrame_[v].clear();
      named_.push_back(named);
    }
    fps_ = fps;
    if (!(fps_ > 0) && dataset.extra.contains("import") && dataset.extra["import"].is_object() &&
        dataset.extra["import"].contains("fps") && dataset.extra["import"]["fps"].is_number())
      fps_ = dataset.extra["import"]["fps"].get<double>();
  }

  std::optional<int> frameset(std::size_t view, long frame) const {
    if (named_[view]) {
      const auto it = byFrame_[view].find(frame);
      if (it == byFrame_[view].end()) return std::nullopt;
      return it->second;
    }
    if (!(fps_ > 0))
      throw Error((dataset_.folder / kDatasetFileName).string(), "camera \"" + dataset_.cameras[view] + "\"", "fps",
                  "its image names carry no frame number: give the frame rate (fps) to match frames by timestamp");
    const double t = frame / fps_;
    const auto& sets = dataset_.framesets;
    const auto it = std::lower_bound(sets.begin(), sets.end(), t,
                                     [](const FrameSet& f, double x) { return f.timestamp < x; });
    const FrameSet* best = nullptr;
    for (auto c : {it, it == sets.begin() ? it : it - 1})
      if (c != sets.end() && (!best || std::abs(c->timestamp - t) < std::abs(best->timestamp - t))) best = &*c;
    if (!best || std::abs(best->timestamp - t) > 0.5 / fps_) return std::nullopt;
    return best->index;
  }

private:
  const Dataset& dataset_;
  std::vector<std::map<long, int>> byFrame_;
  std::vector<bool> named_;
  double fps_ = 0;
};

// Collects the detections of each camera and frame into the source, with the report.
class SourceBuilder {
public:
  SourceBuilder(const Dataset& dataset, const DetectionImportOptions& o) : dataset_(dataset), matcher_(dataset, o.fps) {
    seen_.resize(dataset.cameras.size());
    source_.cameras = dataset.cameras;
    for (const auto& cam : dataset.cameras) source_.report[cam] = {};
  }

  // One frame of one camera; `where` names it in errors.
  void add(std::size_t view, long frame, ViewCandidates people, const std::string& where) {
    DetectionMatchReport& r = source_.report[dataset_.cameras[view]];
    if (!seen_[view].insert(frame).second)
      throw Error(where, "camera \"" + dataset_.cameras[view] + "\"", "frame",
                  "frame " + std::to_string(frame) + " appears twice");
    ++r.files;
    const auto fs = matcher_.frameset(view, frame);
    if (!fs) {
      ++r.unmatched;
      if (r.unmatchedFrames.size() < 10) r.unmatchedFrames.push_back(static_cast<int>(frame));
      return;
    }
    ++r.matched;
    r.people += static_cast<int>(people.size());
    std::stable_sort(people.begin(), people.end(),
                     [](const PoseCandidate& a, const PoseCandidate& b) { return a.score > b.score; });
    auto& views = source_.framesets[*fs];
    if (views.empty()) views.resize(dataset_.cameras.size());
    views[view] = std::move(people);
  }

  DetectionSource finish() {
    for (std::size_t v = 0; v < dataset_.cameras.size(); ++v) {
      DetectionMatchReport& r = source_.report[dataset_.cameras[v]];
      r.framesetsWithout = static_cast<int>(dataset_.framesets.size()) - r.matched;
    }
    return std::move(source_);
  }

private:
  const Dataset& dataset_;
  FrameMatcher matcher_;
  std::vector<std::set<long>> seen_;
  DetectionSource source_;
};

// x, y, confidence triples; `where`/`item`/`field` name them in errors.
std::vector<Keypoint> readTriples(const Json& values, int count, const std::string& layout, const std::string& where,
                                  const std::string& item, const std::string& field) {
  if (!values.is_array() || static_cast<int>(values.size()) != 3 * count)
    throw Error(where, item, field,
                "expected " + std::to_string(3 * count) + " numbers (" + std::to_string(count) + " keypoints of " +
                    layout + ": x, y, confidence) but got " + std::to_string(values.is_array() ? values.size() : 0) +
                    (values.is_array() && values.size() % 3 == 0 ? ": is the layout right?" : ""));
  std::vector<Keypoint> k(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    for (int c = 0; c < 3; ++c)
      if (!values[3 * i + c].is_number())
        throw Error(where, item, field, "keypoint " + std::to_string(i) + " is not three numbers");
    k[i] = {values[3 * i].get<double>(), values[3 * i + 1].get<double>(), values[3 * i + 2].get<double>()};
    if (!std::isfinite(k[i].x) || !std::isfinite(k[i].y) || !(k[i].confidence >= 0) || !std::isfinite(k[i].confidence))
      throw Error(where, item, field,
                  "keypoint " + std::to_string(i) + " has a coordinate that is not finite or a negative confidence");
    k[i].confidence = std::min(k[i].confidence, 1.0);  // some models' heat-map peaks exceed 1 slightly
  }
  return k;
}

// A detection as a candidate: the mapped joints, scored by the mean confidence of what was found.
std::optional<PoseCandidate> toCandidate(Skeleton2D skeleton, const std::vector<Keypoint>& keypoints,
                                         std::optional<double> score = std::nullopt) {
  bool any = false;
  for (bool v : skeleton.valid) any = any || v;
  if (!any) return std::nullopt;
  PoseCandidate c;
  c.skeleton = std::move(skeleton);
  if (score) {
    c.score = *score;
  } else {
    double sum = 0;
    int n = 0;
    for (const auto& k : keypoints)
      if (k.confidence > 0) sum += k.confidence, ++n;
    c.score = n ? sum / n : 0.0;
  }
  return c;
}

std::vector<fs::path> filesIn(const fs::path& dir, const std::string& extension) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == extension) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

void importOpenPose(const Dataset& dataset, const DetectionImportOptions& o, SourceBuilder& builder,
                    const Progress& progress) {
  const KeypointLayout layout = *o.layout;
  const int count = keypointCount(layout);
  const std::string layoutName(keypointLayoutName(layout));
  std::vector<std::pair<std::size_t, fs::path>> folders;
  std::error_code ec;
  for (std::size_t v = 0; v < dataset.cameras.size(); ++v)
    for (const std::string& name : {dataset.cameras[v] + "_json", dataset.cameras[v]})
      if (fs::is_directory(o.input / name, ec)) {
        folders.emplace_back(v, o.input / name);
        break;
      }
  if (folders.empty()) {
    std::string ids;
    for (const auto& c : dataset.cameras) ids += (ids.empty() ? "" : ", ") + c;
    throw Error(o.input.string(), "", "", "no folder <camera>_json or <camera> for any of the dataset's cameras (" + ids + ")");
  }
  std::vector<std::pair<std::size_t, fs::path>> files;
  for (const auto& [v, dir] : folders)
    for (const fs::path& f : filesIn(dir, ".json")) files.emplace_back(v, f);
  for (std::size_t i = 0; i < files.size(); ++i) {
    progress.throwIfCancelled();
    if (i % 50 == 0) progress(i, files.size(), "reading detections");
    const auto& [v, file] = files[i];
    const std::string where = file.string();
    const long frame = frameNumberOf(file.stem().string(), dataset.cameras[v], where, "", "file name");
    const Json json = readJsonFile(file);
    if (!json.is_object() || !json.contains("people") || !json["people"].is_array())
      throw Error(where, "", "people", "expected an OpenPose file with a list of people");
    ViewCandidates people;
    for (std::size_t p = 0; p < json["people"].size(); ++p) {
      const Json& person = json["people"][p];
      const std::string item = "person " + std::to_string(p);
      if (!person.is_object() || !person.contains("pose_keypoints_2d"))
        throw Error(where, item, "pose_keypoints_2d", "missing");
      const auto k = readTriples(person["pose_keypoints_2d"], count, layoutName, where, item, "pose_keypoints_2d");
      if (auto c = toCandidate(mapKeypoints(layout, k), k)) people.push_back(std::move(*c));
    }
    builder.add(v, frame, std::move(people), where);
  }
  progress(files.size(), files.size(), "reading detections");
}

// The dataset camera an image path belongs to: a folder named after it, else a name starting with it.
std::optional<std::size_t> cameraOfPath(const Dataset& dataset, const fs::path& path) {
  for (const auto& part : path.parent_path())
    for (std::size_t v = 0; v < dataset.cameras.size(); ++v)
      if (part.string() == dataset.cameras[v]) return v;
  const std::string name = path.filename().string();
  std::optional<std::size_t> best;
  for (std::size_t v = 0; v < dataset.cameras.size(); ++v) {
    const std::string& id = dataset.cameras[v];
    if (name.compare(0, id.size(), id) == 0 && (!best || id.size() > dataset.cameras[*best].size())) best = v;
  }
  return best;
}

void importCoco(const Dataset& dataset, const DetectionImportOptions& o, SourceBuilder& builder, const Progress& progress) {
  const KeypointLayout layout = *o.layout;
  const int count = keypointCount(layout);
  const std::string layoutName(keypointLayoutName(layout));
  const std::string where = o.input.string();
  std::map<long long, std::string> imageNames;
  if (!o.images.empty()) {
    const Json images = readJsonFile(o.images);
    const JsonReader r(o.images.string());
    const Json& list = r.require(images, "images");
    if (!list.is_array()) r.fail("images", "expected a list of images");
    for (const auto& im : list) {
      const JsonReader ir = r.withItem("image " + (im.contains("id") ? im["id"].dump() : std::string("?")));
      imageNames[wholeId(ir, im, "id")] = ir.string(im, "file_name");
    }
  }
  const Json results = readJsonFile(o.input);
  if (!results.is_array()) throw Error(where, "", "", "expected a COCO results file: a list of detections");
  // Per (camera, frame) the people, in file order.
  std::map<std::pair<std::size_t, long>, std::pair<ViewCandidates, std::string>> frames;
  for (std::size_t i = 0; i < results.size(); ++i) {
    progress.throwIfCancelled();
    const Json& d = results[i];
    const std::string item = "detection " + std::to_string(i);
    const JsonReader r(where, item);
    if (!d.is_object()) r.fail("", "expected an object");
    std::string file;
    if (d.contains("file_name")) {
      file = r.string(d, "file_name");
    } else {
      const long long id = wholeId(r, d, "image_id");
      if (o.images.empty()) r.fail("image_id", "needs the COCO file of the images (images) to find its file name");
      const auto it = imageNames.find(id);
      if (it == imageNames.end()) r.fail("image_id", "no image " + std::to_string(id) + " in " + o.images.string());
      file = it->second;
    }
    const fs::path path(file);
    const auto view = cameraOfPath(dataset, path);
    if (!view) r.fail("file_name", "\"" + file + "\" names none of the dataset's cameras (as a folder or a prefix)");
    const long frame = frameNumberOf(path.stem().string(), dataset.cameras[*view], where, item, "file_name");
    const auto k = readTriples(r.require(d, "keypoints"), count, layoutName, where, item, "keypoints");
    const std::optional<double> score = d.contains("score") ? std::optional<double>(r.number(d, "score")) : std::nullopt;
    auto& entry = frames[{*view, frame}];
    if (entry.second.empty()) entry.second = where + ": " + file;
    if (auto c = toCandidate(mapKeypoints(layout, k), k, score)) entry.first.push_back(std::move(*c));
  }
  for (auto& [key, value] : frames) builder.add(key.first, key.second, std::move(value.first), where);
}

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    const auto a = cell.find_first_not_of(" \t\r\""), b = cell.find_last_not_of(" \t\r\"");
    cells.push_back(a == std::string::npos ? std::string() : cell.substr(a, b - a + 1));
  }
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

KeypointMapping readMapping(const fs::path& path) {
  const Json json = readJsonFile(path);
  const JsonReader r(path.string());
  if (!json.is_object()) r.fail("", "expected an object: joint name -> body part name or list of names");
  KeypointMapping m;
  for (const auto& [joint, parts] : json.items()) {
    const auto j = jointFromName(joint);
    if (!j) r.fail(joint, "not a joint (head, neck, right_shoulder, ..., left_ankle)");
    if (parts.is_string()) {
      m.sources[*j] = {parts.get<std::string>()};
    } else if (parts.is_array() && !parts.empty()) {
      for (const auto& p : parts) {
        if (!p.is_string()) r.fail(joint, "expected a body part name or a list of names");
        m.sources[*j].push_back(p.get<std::string>());
      }
    } else {
      r.fail(joint, "expected a body part name or a list of names");
    }
  }
  return m;
}

void importDlc(const Dataset& dataset, const DetectionImportOptions& o, SourceBuilder& builder, const Progress& progress) {
  KeypointMapping mapping;
  if (!o.mapping.empty()) {
    mapping = readMapping(o.mapping);
  } else {
    for (int j = 0; j < kJointCount; ++j) mapping.sources[j] = {std::string(jointName(j))};
  }
  std::vector<fs::path> files;
  std::error_code ec;
  if (fs::is_directory(o.input, ec)) {
    files = filesIn(o.input, ".csv");
  } else {
    files.push_back(o.input);
  }
  bool any = false;
  for (const fs::path& file : files) {
    progress.throwIfCancelled();
    const std::string where = file.string();
    const auto view = cameraOfPath(dataset, fs::path(file.filename()));
    if (!view) continue;
    any = true;
    // Bounded: a FIFO or /dev/zero named like a camera's CSV is refused, not read without end.
    std::istringstream in(readFileBytes(file));
    std::string line;
    std::vector<std::string> individuals, parts, coords;
    std::vector<std::vector<std::string>> rows;
    int lineNo = 0;
    while (std::getline(in, line)) {
      ++lineNo;
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      auto cells = splitCsvLine(line);
      const std::string& head = cells.front();
      if (head == "scorer") continue;
      if (head == "individuals") individuals = std::move(cells);
      else if (head == "bodyparts") parts = std::move(cells);
      else if (head == "coords") coords = std::move(cells);
      else rows.push_back(std::move(cells));
    }
    if (parts.empty() || coords.empty() || parts.size() != coords.size())
      throw Error(where, "", "bodyparts", "expected DeepLabCut's header rows scorer, [individuals,] bodyparts, coords");
    // Leading index columns: the first is the row label, further empty coords cells (labelled-data paths).
    std::size_t first = 1;
    while (first < coords.size() && coords[first].empty()) ++first;
    struct Column {
      std::string individual, part;
      std::size_t x = 0, y = 0, likelihood = 0;
    };
    std::vector<Column> columns;
    for (std::size_t c = first; c < coords.size(); ++c) {
      const std::string individual = individuals.empty() ? std::string() : individuals[c];
      auto it = std::find_if(columns.begin(), columns.end(),
                             [&](const Column& k) { return k.individual == individual && k.part == parts[c]; });
      if (it == columns.end()) {
        columns.push_back({individual, parts[c]});
        it = columns.end() - 1;
      }
      if (coords[c] == "x") it->x = c;
      else if (coords[c] == "y") it->y = c;
      else if (coords[c] == "likelihood") it->likelihood = c;
      else throw Error(where, "column " + std::to_string(c + 1), "coords", "expected x, y or likelihood but got \"" + coords[c] + "\"");
    }
    std::vector<std::string> people;  // individuals in order ("" for single-animal files)
    for (const auto& k : columns)
      if (std::find(people.begin(), people.end(), k.individual) == people.end()) people.push_back(k.individual);
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const auto& row = rows[r];
      const std::string item = "row " + std::to_string(r + 1) + " (\"" + row.front() + "\")";
      if (row.size() != coords.size())
        throw Error(where, item, "", "expected " + std::to_string(coords.size()) + " columns but got " + std::to_string(row.size()));
      const std::string label = row[first - 1];
      const long frame = frameNumberOf(fs::path(label).stem().string(), dataset.cameras[*view], where, item, "row label");
      ViewCandidates detections;
      for (const std::string& person : people) {
        std::vector<std::string> names;
        std::vector<Keypoint> keypoints;
        for (const auto& k : columns) {
          if (k.individual != person) continue;
          if (!k.x || !k.y || !k.likelihood)
            throw Error(where, "body part \"" + k.part + "\"", "coords", "needs x, y and likelihood columns");
          Keypoint p;
          // Empty cells: the part was not found (multi-animal files leave absent individuals empty).
          if (!row[k.x].empty() && !row[k.y].empty() && !row[k.likelihood].empty()) {
            const auto x = wholeCellNumber(row[k.x]), y = wholeCellNumber(row[k.y]),
                       likelihood = wholeCellNumber(row[k.likelihood]);
            if (!x || !y || !likelihood)
              throw Error(where, item, k.part,
                          "not a number: \"" + (!x ? row[k.x] : !y ? row[k.y] : row[k.likelihood]) + "\"");
            p = {*x, *y, *likelihood};
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.confidence)) p = {};
            p.confidence = std::clamp(p.confidence, 0.0, 1.0);
          }
          names.push_back(k.part);
          keypoints.push_back(p);
        }
        if (auto c = toCandidate(mapNamedKeypoints(mapping, names, keypoints), keypoints))
          detections.push_back(std::move(*c));
      }
      builder.add(*view, frame, std::move(detections), where);
    }
  }
  if (!any) throw Error(o.input.string(), "", "", "no CSV file named after one of the dataset's cameras");
}

}  // namespace

DetectionFormat detectionFormatFromName(const std::string& name, const std::string& field) {
  if (name == "openpose") return DetectionFormat::OpenPose;
  if (name == "coco") return DetectionFormat::Coco;
  if (name == "dlc") return DetectionFormat::Dlc;
  throw Error("", "", field, "expected openpose, coco or dlc but got \"" + name + "\"");
}

std::string detectionFormatName(DetectionFormat format) {
  switch (format) {
    case DetectionFormat::OpenPose: return "openpose";
    case DetectionFormat::Coco: return "coco";
    case DetectionFormat::Dlc: return "dlc";
  }
  return "openpose";
}

DetectionSource importDetections(const Dataset& dataset, const DetectionImportOptions& o, const Progress& progress) {
  std::error_code ec;
  if (!fs::exists(o.input, ec)) throw Error(o.input.string(), "", "", "not found");
  if (o.format != DetectionFormat::Dlc && !o.layout)
    throw Error("", "", "layout", "the keypoint layout must be given (body_25, body_25b, coco_18, halpe_26, coco_17)");
  if (!(o.fps >= 0) || !std::isfinite(o.fps)) throw Error("", "", "fps", "expected a positive frame rate");
  if (!o.name.empty() && !isDetectionSourceName(o.name))
    throw Error("", "", "name", "a source name is letters, digits, '-', '_' and '.' and does not start with '.'");
  if (o.format == DetectionFormat::Dlc && o.layout)
    throw Error("", "", "layout", "applies to openpose and coco (dlc maps its body parts by name or by the mapping)");
  if (o.format != DetectionFormat::Dlc && !o.mapping.empty()) throw Error("", "", "mapping", "applies to dlc only");
  if (o.format != DetectionFormat::Coco && !o.images.empty()) throw Error("", "", "images", "applies to coco only");
  SourceBuilder builder(dataset, o);
  switch (o.format) {
    case DetectionFormat::OpenPose: importOpenPose(dataset, o, builder, progress); break;
    case DetectionFormat::Coco: importCoco(dataset, o, builder, progress); break;
    case DetectionFormat::Dlc: importDlc(dataset, o, builder, progress); break;
  }
  DetectionSource source = builder.finish();
  if (source.framesets.empty()) {
    int files = 0;
    for (const auto& [camera, r] : source.report) files += r.files;
    throw Error(o.input.string(), "", "",
                "none of its " + std::to_string(files) + " frame(s) of detections matched a frame-set of the dataset: nothing to import");
  }
  source.format = detectionFormatName(o.format);
  source.layout = o.layout ? std::string(keypointLayoutName(*o.layout)) : "mapping";
  source.name = o.name.empty() ? detectionSourceName(source.format, source.layout) : o.name;
  source.importedFrom = fs::absolute(o.input).lexically_normal().string();
  return source;
}

}  // namespace mvreid
