#pragma once
// The people of a dataset: adding, naming, describing, merging and removing identities, with
// their annotations kept consistent (an annotation never refers to a person that is not listed
// once the list is non-empty). An empty list is a valid state: a fresh import has nobody yet.
// Each function checks its arguments first and changes nothing when it throws.

#include <filesystem>
#include <string>
#include <vector>

#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"

namespace mvreid {

class DatasetStore;

using Persons = std::vector<DatasetPerson>;

const DatasetPerson* findPerson(const Persons& persons, const std::string& id);
// What the user sees for a person: the name, else the id.
std::string personLabel(const DatasetPerson& person);

// The first free id of A, B, ..., Z, AA, AB, ...
std::string nextPersonId(const Persons& persons);
// Ids are short printable text: 1-64 characters, no control characters, no leading or
// trailing space. Throws Error naming the field.
void checkPersonId(const std::string& id);

// Appends `person` (an empty id takes nextPersonId); returns the id. Throws Error for an id
// that is taken or malformed.
std::string addPerson(Persons& persons, DatasetPerson person);
void setPersonName(Persons& persons, const std::string& id, const std::string& name);
void setPersonDescription(Persons& persons, const std::string& id, const std::string& description);
// Gives person `id` the id `newId` everywhere (persons and annotations); returns the number of
// annotated views that changed.
int changePersonId(Persons& persons, Annotations& annotations, const std::string& id, const std::string& newId);
// Every annotation of `from` becomes one of `into`, then `from` leaves the list; returns the
// number of views that moved. Refused (Error naming the first such view) when both are
// annotated in one view: two skeletons there are two people.
int mergePersons(Persons& persons, Annotations& annotations, const std::string& from, const std::string& into);
// Removes the person and every annotation of theirs; returns how many views were dropped.
int removePerson(Persons& persons, Annotations& annotations, const std::string& id);
// The number of views (frame-set, camera) annotated with this identity.
int annotatedViewsOf(const Annotations& annotations, const std::string& id);

// Writes the dataset's persons (dataset.json, when they differ from `savedPersons`, what it holds
// now) and its annotations (a file inside the dataset folder) as one edit of the dataset store:
// both files or neither, under the dataset's lock.
void saveAnnotatedDataset(const Dataset& dataset, const Persons& savedPersons, const Annotations& annotations,
                          const std::filesystem::path& annotationsFile);
// The same edit added to a store the caller holds (commit() is the caller's).
void stageAnnotatedDataset(DatasetStore& store, const Dataset& dataset, const Persons& savedPersons,
                           const Annotations& annotations, const std::filesystem::path& annotationsFile);
// dataset.json alone (the calibration is left as it is), through the store.
void saveDatasetFile(const Dataset& dataset);

}  // namespace mvreid
