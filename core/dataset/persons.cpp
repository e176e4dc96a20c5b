#include "dataset/persons.hpp"

#include <algorithm>
#include <set>
#include <tuple>

#include "dataset/dataset_store.hpp"
#include "util/error.hpp"

namespace mvreid {

namespace {

std::string personItem(const std::string& id) { return "person \"" + id + "\""; }

DatasetPerson& require(Persons& persons, const std::string& id) {
  for (DatasetPerson& p : persons)
    if (p.id == id) return p;
  throw Error("", personItem(id), "id", "no such person in the dataset");
}

void requireNew(const Persons& persons, const std::string& id) {
  checkPersonId(id);
  if (findPerson(persons, id)) throw Error("", personItem(id), "id", "already a person of the dataset");
}

// Spreadsheet column names: 0 -> A, 25 -> Z, 26 -> AA.
std::string letters(int n) {
  std::string out;
  for (++n; n > 0; n = (n - 1) / 26) out.insert(out.begin(), static_cast<char>('A' + (n - 1) % 26));
  return out;
}

}  // namespace

const DatasetPerson* findPerson(const Persons& persons, const std::string& id) {
  for (const DatasetPerson& p : persons)
    if (p.id == id) return &p;
  return nullptr;
}

std::string personLabel(const DatasetPerson& person) { return person.name.empty() ? person.id : person.name; }

std::string nextPersonId(const Persons& persons) {
  for (int n = 0;; ++n) {
    std::string id = letters(n);
    if (!findPerson(persons, id)) return id;
  }
}

void checkPersonId(const std::string& id) {
  if (id.empty()) throw Error("", "person", "id", "empty");
  if (id.size() > 64) throw Error("", personItem(id.substr(0, 16) + "..."), "id", "longer than 64 characters");
  if (std::any_of(id.begin(), id.end(), [](unsigned char c) { return c < 0x20 || c == 0x7F; }))
    throw Error("", "person", "id", "contains control characters");
  if (id.front() == ' ' || id.back() == ' ') throw Error("", personItem(id), "id", "starts or ends with a space");
}

std::string addPerson(Persons& persons, DatasetPerson person) {
  if (person.id.empty()) person.id = nextPersonId(persons);
  requireNew(persons, person.id);
  persons.push_back(person);
  return person.id;
}

void setPersonName(Persons& persons, const std::string& id, const std::string& name) { require(persons, id).name = name; }

void setPersonDescription(Persons& persons, const std::string& id, const std::string& description) {
  require(persons, id).description = description;
}

int changePersonId(Persons& persons, Annotations& annotations, const std::string& id, const std::string& newId) {
  DatasetPerson& p = require(persons, id);
  if (newId == id) return 0;
  requireNew(persons, newId);
  p.id = newId;
  int changed = 0;
  for (PersonAnnotation& item : annotations.items) {
    if (item.person != id) continue;
    item.person = newId;
    ++changed;
  }
  return changed;
}

int mergePersons(Persons& persons, Annotations& annotations, const std::string& from, const std::string& into) {
  require(persons, from);
  require(persons, into);
  if (from == into) throw Error("", personItem(from), "", "cannot be merged into itself");
  // The identity rule, checked for every view before anything changes.
  for (const PersonAnnotation& item : annotations.items) {
    if (item.person != from || !identityTaken(annotations, item.frameset, item.camera, into)) continue;
    throw Error("", personItem(from), "",
                "cannot merge into \"" + into + "\": both are annotated in frame-set " + std::to_string(item.frameset) +
                    ", camera \"" + item.camera + "\" (two skeletons in one view are two people)");
  }
  int moved = 0;
  for (PersonAnnotation& item : annotations.items) {
    if (item.person != from) continue;
    item.person = into;
    ++moved;
  }
  persons.erase(std::find_if(persons.begin(), persons.end(), [&](const DatasetPerson& p) { return p.id == from; }));
  return moved;
}

int removePerson(Persons& persons, Annotations& annotations, const std::string& id) {
  require(persons, id);
  const auto before = annotations.items.size();
  std::erase_if(annotations.items, [&](const PersonAnnotation& item) { return item.person == id; });
  persons.erase(std::find_if(persons.begin(), persons.end(), [&](const DatasetPerson& p) { return p.id == id; }));
  return static_cast<int>(before - annotations.items.size());
}

int annotatedViewsOf(const Annotations& annotations, const std::string& id) {
  return static_cast<int>(std::count_if(annotations.items.begin(), annotations.items.end(),
                                        [&](const PersonAnnotation& item) { return item.person == id; }));
}

void saveDatasetFile(const Dataset& dataset) {
  DatasetStore store(dataset.folder);
  store.writeJson(kDatasetFileName, datasetToJson(dataset));
  store.commit();
}

void stageAnnotatedDataset(DatasetStore& store, const Dataset& dataset, const Persons& savedPersons,
                           const Annotations& annotations, const std::filesystem::path& annotationsFile) {
  if (dataset.persons != savedPersons) store.writeJson(kDatasetFileName, datasetToJson(dataset));
  store.writeJson(pathInDataset(store.folder(), annotationsFile), annotationsToJson(annotations));
}

void saveAnnotatedDataset(const Dataset& dataset, const Persons& savedPersons, const Annotations& annotations,
                          const std::filesystem::path& annotationsFile) {
  DatasetStore store(dataset.folder);
  stageAnnotatedDataset(store, dataset, savedPersons, annotations, annotationsFile);
  store.commit();
}

}  // namespace mvreid
