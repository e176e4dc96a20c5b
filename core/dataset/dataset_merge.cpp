#include "dataset/dataset_merge.hpp"

#include <map>
#include <optional>
#include <set>
#include <tuple>
#include <type_traits>
#include <utility>

namespace mvreid {
namespace {

// The fields a merge takes from either side, by index (the key fields are not among them).
struct PersonFields {
  static constexpr int count = 2;
  static std::string name(int i) { return i == 0 ? "name" : "description"; }
  template <typename P>
  static auto& at(P& p, int i) {
    return i == 0 ? p.name : p.description;
  }
  static std::string key(const DatasetPerson& p) { return p.id; }
  static std::string item(const std::string& id) { return "person \"" + id + "\""; }
  static constexpr bool joinAdditions = false;  // two people given one free id are two people
};

struct ViewFields {
  using Key = std::tuple<int, std::string, std::string>;  // frame-set, camera, person
  static constexpr int count = kJointCount;
  static std::string name(int i) { return "joints." + std::string(jointName(i)); }
  template <typename V>
  static auto& at(V& v, int i) {
    return v.joints[static_cast<std::size_t>(i)];
  }
  static Key key(const PersonAnnotation& a) { return {a.frameset, a.camera, a.person}; }
  static std::string item(const Key& k) {
    return "frame-set " + std::to_string(std::get<0>(k)) + ", camera \"" + std::get<1>(k) + "\", person \"" +
           std::get<2>(k) + "\"";
  }
  static constexpr bool joinAdditions = true;  // one person placed in one view on both sides
};

// One value: whoever changed it decides; both, differently, is a conflict (out untouched).
template <typename V>
bool pick(const V& b, const V& m, const V& t, V& out) {
  if (m == b) out = t;
  else if (t == b || t == m) out = m;
  else return false;
  return true;
}

// The first field in which two records of one key differ.
template <typename F, typename R>
std::string firstDifference(const R& a, const R& b) {
  int i = 0;
  while (i + 1 < F::count && F::at(a, i) == F::at(b, i)) ++i;
  return F::name(i);
}

// One person or view (absent: not listed on that side). On a conflict the result is mine.
template <typename F, typename R>
std::optional<R> mergeRecord(const std::optional<R>& b, const std::optional<R>& m, const std::optional<R>& t,
                             const std::string& item, std::vector<MergeConflict>& conflicts) {
  std::optional<R> out;
  if (pick(b, m, t, out)) return out;
  if (m && t && !b && !F::joinAdditions) {
    conflicts.push_back({item, firstDifference<F>(*m, *t), "added here and by another process"});
  } else if (m && t) {  // both changed it (or both added it): field by field, from a blank one if new
    R base = b ? *b : *m;
    if (!b)
      for (int i = 0; i < F::count; ++i) F::at(base, i) = std::remove_cvref_t<decltype(F::at(base, i))>{};
    R merged = *m;
    for (int i = 0; i < F::count; ++i)
      if (!pick(F::at(base, i), F::at(*m, i), F::at(*t, i), F::at(merged, i)))
        conflicts.push_back({item, F::name(i), "changed here and by another process"});
    return merged;
  } else {  // one side removed what the other changed (so it was in the base)
    conflicts.push_back({item, firstDifference<F>(*b, m ? *m : *t),
                         m ? "changed here, removed by another process" : "removed here, changed by another process"});
  }
  return m;
}

// A list merged by key: in mine's order, then theirs' additions in their order.
template <typename F, typename R>
std::vector<R> mergeList(const std::vector<R>& base, const std::vector<R>& mine, const std::vector<R>& theirs,
                         DatasetMerge& out) {
  using Key = decltype(F::key(std::declval<const R&>()));
  std::map<Key, R> bm, mm, tm;
  for (const R& r : base) bm.emplace(F::key(r), r);
  for (const R& r : mine) mm.emplace(F::key(r), r);
  for (const R& r : theirs) tm.emplace(F::key(r), r);
  auto find = [](const std::map<Key, R>& m, const Key& k) {
    const auto it = m.find(k);
    return it == m.end() ? std::nullopt : std::optional<R>(it->second);
  };
  std::vector<R> merged;
  std::set<Key> seen;
  for (const auto* list : {&mine, &theirs, &base}) {
    for (const R& r : *list) {
      const Key k = F::key(r);
      if (!seen.insert(k).second) continue;
      const std::optional<R> mineOne = find(mm, k);
      const std::optional<R> one = mergeRecord<F>(find(bm, k), mineOne, find(tm, k), F::item(k), out.conflicts);
      if (one != mineOne) ++out.takenFromTheirs;
      if (one) merged.push_back(*one);
    }
  }
  return merged;
}

}  // namespace

DatasetMerge mergeAnnotatedDatasets(const AnnotatedDataset& base, const AnnotatedDataset& mine,
                                    const AnnotatedDataset& theirs) {
  DatasetMerge out;
  out.merged.persons = mergeList<PersonFields>(base.persons, mine.persons, theirs.persons, out);
  out.merged.annotations.items =
      mergeList<ViewFields>(base.annotations.items, mine.annotations.items, theirs.annotations.items, out);
  out.merged.annotations.source = mine.annotations.source.empty() ? theirs.annotations.source : mine.annotations.source;
  // Each edit kept the rule that annotations name listed persons; together they must too (one
  // side removed or renamed a person the other annotated). Checked once the rest merged cleanly.
  if (out.ok() && !out.merged.persons.empty())
    for (const PersonAnnotation& a : out.merged.annotations.items)
      if (!a.person.empty() && !findPerson(out.merged.persons, a.person))
        out.conflicts.push_back({ViewFields::item(ViewFields::key(a)), "person",
                                 "names a person the other edit removed or renamed"});
  return out;
}

}  // namespace mvreid
