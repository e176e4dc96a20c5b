#include "dataset/annotations.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <tuple>

#include "util/error.hpp"

namespace mvreid {

namespace {

std::string viewItem(int frameset, const std::string& camera, const std::string& person) {
  return "frame-set " + std::to_string(frameset) + ", camera \"" + camera + "\", person \"" + person + "\"";
}

bool sameKey(const PersonAnnotation& p, int frameset, const std::string& camera, const std::string& person) {
  return p.frameset == frameset && p.camera == camera && p.person == person;
}

PersonAnnotation* findMutable(Annotations& a, int frameset, const std::string& camera, const std::string& person) {
  for (PersonAnnotation& p : a.items)
    if (sameKey(p, frameset, camera, person)) return &p;
  return nullptr;
}

void checkJointIndex(int joint) {
  if (joint < 0 || joint >= kJointCount)
    throw Error("", "", "joint", "index " + std::to_string(joint) + " out of range 0.." + std::to_string(kJointCount - 1));
}

}  // namespace

Skeleton2D PersonAnnotation::skeleton() const {
  Skeleton2D s;
  for (int j = 0; j < kJointCount; ++j) {
    s.joints[j] = Eigen::Vector2d(joints[j].x, joints[j].y);
    s.valid[j] = joints[j].labelled();
  }
  return s;
}

const PersonAnnotation* findAnnotation(const Annotations& a, int frameset, const std::string& camera,
                                       const std::string& person) {
  for (const PersonAnnotation& p : a.items)
    if (sameKey(p, frameset, camera, person)) return &p;
  return nullptr;
}

std::vector<const PersonAnnotation*> annotationsInView(const Annotations& a, int frameset, const std::string& camera) {
  std::vector<const PersonAnnotation*> out;
  for (const PersonAnnotation& p : a.items)
    if (p.frameset == frameset && p.camera == camera) out.push_back(&p);
  return out;
}

std::vector<const PersonAnnotation*> annotationsOfPerson(const Annotations& a, int frameset, const std::string& person) {
  std::vector<const PersonAnnotation*> out;
  for (const PersonAnnotation& p : a.items)
    if (p.frameset == frameset && p.person == person) out.push_back(&p);
  return out;
}

std::optional<PersonAnnotation> putAnnotation(Annotations& a, PersonAnnotation item) {
  if (PersonAnnotation* existing = findMutable(a, item.frameset, item.camera, item.person)) {
    PersonAnnotation previous = *existing;
    *existing = std::move(item);
    return previous;
  }
  a.items.push_back(std::move(item));
  return std::nullopt;
}

std::optional<PersonAnnotation> removeAnnotation(Annotations& a, int frameset, const std::string& camera,
                                                 const std::string& person) {
  auto it = std::find_if(a.items.begin(), a.items.end(),
                         [&](const PersonAnnotation& p) { return sameKey(p, frameset, camera, person); });
  if (it == a.items.end()) return std::nullopt;
  PersonAnnotation removed = std::move(*it);
  a.items.erase(it);
  return removed;
}

JointAnnotation setJoint(Annotations& a, int frameset, const std::string& camera, const std::string& person, int joint,
                         const JointAnnotation& value) {
  checkJointIndex(joint);
  PersonAnnotation* p = findMutable(a, frameset, camera, person);
  if (!p) {
    PersonAnnotation fresh;
    fresh.frameset = frameset;
    fresh.camera = camera;
    fresh.person = person;
    a.items.push_back(std::move(fresh));
    p = &a.items.back();
  }
  const JointAnnotation previous = p->joints[joint];
  p->joints[joint] = value;
  return previous;
}

bool identityTaken(const Annotations& a, int frameset, const std::string& camera, const std::string& person) {
  return findAnnotation(a, frameset, camera, person) != nullptr;
}

void requireIdentityFree(const Annotations& a, int frameset, const std::string& camera, const std::string& person) {
  if (identityTaken(a, frameset, camera, person))
    throw Error("", viewItem(frameset, camera, person), "person", "already annotated in this view");
}

bool insideImage(const Camera& camera, double x, double y) {
  return x >= -0.5 && y >= -0.5 && x <= camera.width - 0.5 && y <= camera.height - 0.5;
}

JointAnnotation clampToImage(const Camera& camera, JointAnnotation joint) {
  joint.x = std::clamp(joint.x, -0.5, camera.width - 0.5);
  joint.y = std::clamp(joint.y, -0.5, camera.height - 0.5);
  return joint;
}

bool setIdentity(Annotations& a, int frameset, const std::string& camera, const std::string& person,
                 const std::string& newPerson) {
  PersonAnnotation* p = findMutable(a, frameset, camera, person);
  if (!p) return false;
  if (person == newPerson) return true;
  requireIdentityFree(a, frameset, camera, newPerson);
  p->person = newPerson;
  return true;
}

Json annotationsToJson(const Annotations& a) {
  Json items = Json::array();
  for (const PersonAnnotation& p : a.items) {
    Json joints = Json::object();
    for (int j = 0; j < kJointCount; ++j) {
      const JointAnnotation& ja = p.joints[j];
      if (!ja.labelled()) continue;
      joints[std::string(jointName(j))] = {ja.x, ja.y, static_cast<int>(ja.visibility)};
    }
    items.push_back({{"frameset", p.frameset}, {"camera", p.camera}, {"person", p.person}, {"joints", joints}});
  }
  Json names = Json::array();
  for (int j = 0; j < kJointCount; ++j) names.push_back(std::string(jointName(j)));
  return {{"schema", kAnnotationsSchema}, {"version", kAnnotationsVersion}, {"source", a.source},
          {"joints", names}, {"annotations", items}};
}

Annotations annotationsFromJson(const Json& j, const std::string& file) {
  const JsonReader r(file);
  if (!j.is_object()) r.fail("", "expected a JSON object");
  const std::string schema = r.string(j, "schema");
  if (schema != kAnnotationsSchema)
    r.fail("schema", "expected \"" + std::string(kAnnotationsSchema) + "\", got \"" + schema + "\"");
  const int version = r.integer(j, "version");
  if (version != kAnnotationsVersion)
    r.fail("version", "unsupported version " + std::to_string(version) + " (this build reads " +
                          std::to_string(kAnnotationsVersion) + ")");
  Annotations a;
  if (j.contains("source")) a.source = r.string(j, "source");
  const Json& items = r.require(j, "annotations");
  if (!items.is_array()) r.fail("annotations", "expected an array");
  std::set<std::tuple<int, std::string, std::string>> keys;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const Json& it = items[i];
    const JsonReader ir = r.withItem("annotations[" + std::to_string(i) + "]");
    PersonAnnotation p;
    p.frameset = ir.integer(it, "frameset");
    p.camera = ir.string(it, "camera");
    if (p.camera.empty()) ir.fail("camera", "empty");
    p.person = it.contains("person") ? ir.string(it, "person") : std::string();
    const JsonReader pr = r.withItem(viewItem(p.frameset, p.camera, p.person));
    if (!keys.insert({p.frameset, p.camera, p.person}).second) pr.fail("person", "annotated twice in this view");
    const Json& joints = pr.require(it, "joints");
    if (!joints.is_object()) pr.fail("joints", "expected an object joint name -> [x, y, visibility]");
    for (auto jt = joints.begin(); jt != joints.end(); ++jt) {
      const std::string field = "joints." + jt.key();
      const auto joint = jointFromName(jt.key());
      if (!joint) pr.fail(field, "unknown joint name (expected one of head, neck, right_shoulder, ...)");
      const Json& v = jt.value();
      if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number_integer())
        pr.fail(field, "expected [x, y, visibility] with an integer visibility");
      const double x = v[0].get<double>(), y = v[1].get<double>();
      if (!std::isfinite(x) || !std::isfinite(y)) pr.fail(field, "coordinates not finite");
      const std::int64_t vis = v[2].is_number_unsigned() ? std::min<std::uint64_t>(v[2].get<std::uint64_t>(), 99) : v[2].get<std::int64_t>();
      if (vis < 0 || vis > 2)
        pr.fail(field, "visibility " + std::to_string(vis) + " out of range (0 unlabelled, 1 occluded, 2 visible)");
      p.joints[*joint] = {x, y, static_cast<Visibility>(vis)};
    }
    a.items.push_back(std::move(p));
  }
  return a;
}

Annotations loadAnnotations(const std::filesystem::path& path) {
  return annotationsFromJson(readJsonFile(path), path.string());
}

void saveAnnotations(const Annotations& a, const std::filesystem::path& path) {
  writeJsonFileAtomic(path, annotationsToJson(a));
}

void validateAnnotations(const Annotations& a, const Dataset& d, const std::string& file) {
  for (const PersonAnnotation& p : a.items) {
    const std::string item = viewItem(p.frameset, p.camera, p.person);
    if (!d.findFrameSet(p.frameset))
      throw Error(file, item, "frameset", "index " + std::to_string(p.frameset) + " is not a frame-set of the dataset");
    const auto cam = d.cameraIndex(p.camera);
    if (!cam) throw Error(file, item, "camera", "not a camera of the dataset");
    if (!p.person.empty() && !d.persons.empty() && !d.findPerson(p.person))
      throw Error(file, item, "person", "not a person of the dataset");
    const auto rc = d.rig.indexOf(p.camera);
    if (!rc) continue;
    const Camera& c = d.rig.cameras[*rc];
    for (int j = 0; j < kJointCount; ++j) {
      const JointAnnotation& ja = p.joints[j];
      if (!ja.labelled()) continue;
      if (!insideImage(c, ja.x, ja.y))
        throw Error(file, item, "joints." + std::string(jointName(j)),
                    "(" + std::to_string(ja.x) + ", " + std::to_string(ja.y) + ") is outside the " +
                        std::to_string(c.width) + "x" + std::to_string(c.height) + " image");
    }
  }
}

Json exportCocoKeypoints(const Dataset& d, const Annotations& a) {
  Json images = Json::array(), anns = Json::array();
  std::map<std::pair<int, std::string>, int> imageIds;
  int nextImage = 1, nextAnn = 1;
  for (const PersonAnnotation& p : a.items) {
    const FrameSet* f = d.findFrameSet(p.frameset);
    if (!f) throw Error("", viewItem(p.frameset, p.camera, p.person), "frameset", "not a frame-set of the dataset");
    auto key = std::make_pair(p.frameset, p.camera);
    auto found = imageIds.find(key);
    if (found == imageIds.end()) {
      const auto path = d.imagePath(*f, p.camera);
      const auto size = readImageSize(path);
      if (!size) throw Error(path.string(), "", "", "cannot read the image size");
      found = imageIds.emplace(key, nextImage).first;
      images.push_back({{"id", nextImage},
                        {"file_name", f->images.at(p.camera)},
                        {"width", size->width},
                        {"height", size->height},
                        {"frameset", p.frameset},
                        {"camera", p.camera}});
      ++nextImage;
    }
    Json kp = Json::array();
    int labelled = 0;
    double x0 = std::numeric_limits<double>::max(), y0 = x0, x1 = -x0, y1 = -x0;
    for (int j = 0; j < kJointCount; ++j) {
      const JointAnnotation& ja = p.joints[j];
      if (!ja.labelled()) {
        kp.insert(kp.end(), {0, 0, 0});  // COCO: unlabelled keypoints are written as 0,0,0
        continue;
      }
      kp.insert(kp.end(), {ja.x, ja.y, static_cast<int>(ja.visibility)});
      ++labelled;
      x0 = std::min(x0, ja.x);
      y0 = std::min(y0, ja.y);
      x1 = std::max(x1, ja.x);
      y1 = std::max(y1, ja.y);
    }
    Json bbox = labelled ? Json::array({x0, y0, x1 - x0, y1 - y0}) : Json::array({0, 0, 0, 0});
    anns.push_back({{"id", nextAnn++},
                    {"image_id", found->second},
                    {"category_id", 1},
                    {"keypoints", kp},
                    {"num_keypoints", labelled},
                    {"bbox", bbox},
                    {"area", labelled ? (x1 - x0) * (y1 - y0) : 0.0},
                    {"iscrowd", 0},
                    {"person", p.person}});
  }
  Json names = Json::array(), bones = Json::array();
  for (int j = 0; j < kJointCount; ++j) names.push_back(std::string(jointName(j)));
  for (const auto& [a0, b0] : skeletonBones()) bones.push_back({a0 + 1, b0 + 1});  // COCO is 1-based here
  Json info = {{"description", d.name}, {"version", "1"}};
  if (d.isSynthetic()) info["synthetic"] = d.synthetic;
  return {{"info", info},
          {"images", images},
          {"annotations", anns},
          {"categories", Json::array({{{"id", 1}, {"name", "person"}, {"supercategory", "person"},
                                       {"keypoints", names}, {"skeleton", bones}}})}};
}

}  // namespace mvreid
