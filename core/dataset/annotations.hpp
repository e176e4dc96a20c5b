#pragma once
// Ground-truth annotations: per frame-set, camera and person, the 14 joints with x, y and a
// visibility flag (0 unlabelled, 1 labelled but occluded, 2 visible), plus the person identity
// of each detection. A plain struct with small mutation functions so an undo stack can wrap
// every edit (each mutation returns what it replaced).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dataset/dataset.hpp"
#include "skeleton/skeleton.hpp"
#include "util/json_file.hpp"

namespace mvreid {

inline constexpr const char* kAnnotationsSchema = "mvreid.annotations";
inline constexpr int kAnnotationsVersion = 1;
inline constexpr const char* kAnnotationsFileName = "annotations.json";

enum class Visibility : int { Unlabelled = 0, Occluded = 1, Visible = 2 };

struct JointAnnotation {
  double x = 0.0, y = 0.0;  // pixels of the original image, 0-based
  Visibility visibility = Visibility::Unlabelled;
  bool labelled() const { return visibility != Visibility::Unlabelled; }
  bool operator==(const JointAnnotation&) const = default;
};

// One annotated person in one view of one frame-set.
struct PersonAnnotation {
  int frameset = 0;     // FrameSet::index
  std::string camera;   // camera id
  std::string person;   // identity (DatasetPerson::id); empty = not identified yet
  PerJoint<JointAnnotation> joints{};
  bool operator==(const PersonAnnotation&) const = default;

  // Labelled joints (visibility >= 1) as a Skeleton2D.
  Skeleton2D skeleton() const;
};

struct Annotations {
  std::string source;  // e.g. "manual", "ground truth (synthetic demo)"
  std::vector<PersonAnnotation> items;  // unique by (frameset, camera, person)
};

// --- queries --------------------------------------------------------------------------------
const PersonAnnotation* findAnnotation(const Annotations& a, int frameset, const std::string& camera,
                                       const std::string& person);
// All people annotated in one view, in stored order.
std::vector<const PersonAnnotation*> annotationsInView(const Annotations& a, int frameset,
                                                       const std::string& camera);
// Everything annotated for one person in one frame-set, one entry per camera.
std::vector<const PersonAnnotation*> annotationsOfPerson(const Annotations& a, int frameset,
                                                         const std::string& person);

// --- rules ------------------------------------------------------------------------------------
// The identity rule: a person is annotated at most once per view, so `person` may take a
// skeleton in (frameset, camera) only if no other annotation there has that identity yet.
bool identityTaken(const Annotations& a, int frameset, const std::string& camera, const std::string& person);
// Throws Error naming the view when identityTaken.
void requireIdentityFree(const Annotations& a, int frameset, const std::string& camera, const std::string& person);

// A joint lies on the image when its pixel centre coordinates are within the image's extent
// [-0.5, width - 0.5] x [-0.5, height - 0.5]; nothing outside it is ever written.
bool insideImage(const Camera& camera, double x, double y);
// The nearest point of that extent.
JointAnnotation clampToImage(const Camera& camera, JointAnnotation joint);

// --- mutations (each returns what it replaced, for undo) --------------------------------------
// Inserts or replaces the whole annotation of (frameset, camera, person); returns the previous one.
std::optional<PersonAnnotation> putAnnotation(Annotations& a, PersonAnnotation item);
// Removes it; returns the removed one (nullopt if there was none).
std::optional<PersonAnnotation> removeAnnotation(Annotations& a, int frameset, const std::string& camera,
                                                 const std::string& person);
// Sets one joint (creating the person's annotation if needed); returns the previous joint value.
// Throws Error for a joint index out of range.
JointAnnotation setJoint(Annotations& a, int frameset, const std::string& camera, const std::string& person,
                         int joint, const JointAnnotation& value);
// Renames the identity of one detection; returns false if there is none. Throws Error if the new
// identity is already annotated in that view (the identity rule).
bool setIdentity(Annotations& a, int frameset, const std::string& camera, const std::string& person,
                 const std::string& newPerson);

// --- files ------------------------------------------------------------------------------------
// {"schema": "mvreid.annotations", "version": 1, "source": ..., "annotations": [
//   {"frameset": 0, "camera": "cam1", "person": "p1", "joints": {"head": [x, y, v], ...}}]}
// Joints not listed are unlabelled.
Json annotationsToJson(const Annotations& a);
// Throws Error naming the file, item and field: wrong schema/version, unknown joint name,
// visibility out of range, duplicates.
Annotations annotationsFromJson(const Json& json, const std::string& file);
Annotations loadAnnotations(const std::filesystem::path& path);
// Atomic: temporary file, fsync, rename.
void saveAnnotations(const Annotations& a, const std::filesystem::path& path);

// Checks references against a dataset: frame-set index, camera and person must exist, joints
// inside the image. Throws Error naming `file`, the item and the field.
void validateAnnotations(const Annotations& a, const Dataset& dataset, const std::string& file);

// COCO keypoints JSON (images with real sizes, one annotation per person and view, keypoints
// [x, y, v] in COCO's visibility convention, which is the same 0/1/2, 14 keypoints in project order).
Json exportCocoKeypoints(const Dataset& dataset, const Annotations& a);

}  // namespace mvreid
