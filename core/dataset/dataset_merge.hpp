#pragma once
// Three-way merge of a dataset's persons and annotations: a writer that read `base`, made `mine`
// of it, and finds `theirs` on disk (another process's edit in between) keeps both edits where
// they touch different fields: a person's name and description, each joint of a view (a view both
// sides added joins their joints). Conflicts are named (person or view, and field) and the caller
// refuses to write, never over the other edit: the same field changed differently, a person or
// view one side removed and the other changed, one id given to two new people, or a merge that
// would leave an annotation of a person no longer listed.

#include <string>
#include <vector>

#include "dataset/annotations.hpp"
#include "dataset/persons.hpp"

namespace mvreid {

struct AnnotatedDataset {
  Persons persons;
  Annotations annotations;
};

struct MergeConflict {
  std::string item;    // `person "A"`, `frame-set 3, camera "c1", person "B"`
  std::string field;   // "name", "description", "joints.head", "person"
  std::string reason;  // e.g. "changed here and by another process"
  bool operator==(const MergeConflict&) const = default;
};

struct DatasetMerge {
  AnnotatedDataset merged;             // meaningful only when ok()
  int takenFromTheirs = 0;             // people and views that differ from `mine` in `merged`
  std::vector<MergeConflict> conflicts;
  bool ok() const { return conflicts.empty(); }
};

DatasetMerge mergeAnnotatedDatasets(const AnnotatedDataset& base, const AnnotatedDataset& mine,
                                    const AnnotatedDataset& theirs);

}  // namespace mvreid
