// mvreid persons list|add|rename|describe|merge|remove: the people of a dataset, with their
// annotations kept consistent (the studio's People list does the same through core).

#include <cstdio>
#include <filesystem>

#include "cli/command.hpp"
#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "dataset/dataset_store.hpp"
#include "dataset/persons.hpp"
#include "util/error.hpp"
#include "util/file_io.hpp"

namespace mvreid::cli {
namespace {
namespace fs = std::filesystem;

struct PersonsOptions {
  std::string dataset, person, id, name, description, into;
  bool nameSet = false, withAnnotations = false;
};

// The dataset (images not opened: people do not need them) and its annotations, if any.
struct Opened {
  Dataset dataset;
  Persons saved;
  Annotations annotations;
  bool hadAnnotations = false;
  fs::path annotationsFile;
};

Opened openDataset(const PersonsOptions& o) {
  // The one command that edits its dataset in place: dataset.json and annotations.json are read
  // and written back (under the dataset's lock, see edit()), so they are not protected as inputs.
  protectInputs(false);
  DatasetLoadOptions load;
  load.checkImages = false;
  Opened d{loadDataset(o.dataset, load), {}, {}, false, {}};
  d.saved = d.dataset.persons;
  d.annotationsFile = d.dataset.folder / kAnnotationsFileName;
  d.hadAnnotations = fs::exists(d.annotationsFile);
  if (d.hadAnnotations) d.annotations = loadAnnotations(d.annotationsFile);
  return d;
}

// One edit: the dataset is locked, read, changed by `change` and written back in one transaction,
// so edits of other processes in between are neither lost nor half-seen.
template <typename F>
void edit(const PersonsOptions& o, F&& change) {
  DatasetStore store(o.dataset);
  Opened d = openDataset(o);
  const Annotations before = d.annotations;
  change(d);
  if (!d.hadAnnotations && d.annotations.items.empty() && before.items.empty()) {
    store.writeJson(kDatasetFileName, datasetToJson(d.dataset));
  } else {
    stageAnnotatedDataset(store, d.dataset, d.saved, d.annotations, d.annotationsFile);
  }
  if (interruptFlag()->load()) throw Cancelled();
  store.commit();
}

// Core's errors name no file: they are about dataset.json.
template <typename F>
void inDataset(const Opened& d, F&& f) {
  try {
    f();
  } catch (const Error& e) {
    throw e.inFile((d.dataset.folder / kDatasetFileName).string());
  }
}

void runList(const PersonsOptions& o) {
  const Opened d = openDataset(o);
  Json out = Json::array();
  for (const DatasetPerson& p : d.dataset.persons)
    out.push_back({{"id", p.id}, {"name", p.name}, {"description", p.description},
                   {"annotated_views", annotatedViewsOf(d.annotations, p.id)}});
  emitJson(out, "-");
}

void runAdd(const PersonsOptions& o) {
  std::string id, all;
  edit(o, [&](Opened& d) {
    inDataset(d, [&] { id = addPerson(d.dataset.persons, {o.id, o.name, o.description}); });
    for (const DatasetPerson& p : d.dataset.persons) all += (all.empty() ? "" : ", ") + p.id;
  });
  std::printf("added person %s (persons: %s)\n", id.c_str(), all.c_str());
}

void runRename(const PersonsOptions& o) {
  if (!o.nameSet && o.id.empty()) throw Error("", "", "--name", "give --name NAME, --id NEW_ID or both");
  int views = 0;
  edit(o, [&](Opened& d) {
    inDataset(d, [&] {
      if (!findPerson(d.dataset.persons, o.person))
        throw Error("", "person \"" + o.person + "\"", "id", "no such person in the dataset");
      if (!o.id.empty()) views = changePersonId(d.dataset.persons, d.annotations, o.person, o.id);
      if (o.nameSet) setPersonName(d.dataset.persons, o.id.empty() ? o.person : o.id, o.name);
    });
  });
  if (!o.id.empty()) std::printf("person %s is now %s (%d annotated views)\n", o.person.c_str(), o.id.c_str(), views);
  if (o.nameSet) std::printf("person %s is named \"%s\"\n", (o.id.empty() ? o.person : o.id).c_str(), o.name.c_str());
}

void runDescribe(const PersonsOptions& o) {
  edit(o, [&](Opened& d) { inDataset(d, [&] { setPersonDescription(d.dataset.persons, o.person, o.description); }); });
  std::printf("person %s: %s\n", o.person.c_str(), o.description.c_str());
}

void runMerge(const PersonsOptions& o) {
  int views = 0;
  edit(o, [&](Opened& d) { inDataset(d, [&] { views = mergePersons(d.dataset.persons, d.annotations, o.person, o.into); }); });
  std::printf("merged person %s into %s (%d annotated views moved)\n", o.person.c_str(), o.into.c_str(), views);
}

void runRemove(const PersonsOptions& o) {
  int views = 0;
  edit(o, [&](Opened& d) {
    views = annotatedViewsOf(d.annotations, o.person);
    if (views > 0 && !o.withAnnotations)
      throw Error((d.dataset.folder / kDatasetFileName).string(), "person \"" + o.person + "\"", "",
                  "has " + std::to_string(views) + " annotated views; --with-annotations removes them too");
    inDataset(d, [&] { removePerson(d.dataset.persons, d.annotations, o.person); });
  });
  std::printf("removed person %s (%d annotated views dropped)\n", o.person.c_str(), views);
}

void setupPersons(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("persons", "List, add, rename, describe, merge or remove the people of a dataset");
  cmd->require_subcommand(1);
  auto o = std::make_shared<PersonsOptions>();
  auto sub = [&](const char* name, const char* help, void (*run)(const PersonsOptions&)) {
    CLI::App* s = cmd->add_subcommand(name, help);
    s->add_option("--dataset", o->dataset, "Dataset folder (holding dataset.json)")->required();
    s->callback([o, run] { run(*o); });
    return s;
  };
  sub("list", "The people as JSON: id, name, description and annotated views", runList);
  CLI::App* a = sub("add", "Add a person (the id defaults to the next free letter: A, B, ...)", runAdd);
  a->add_option("--id", o->id, "Identity the annotations refer to");
  a->add_option("--name", o->name, "Name shown instead of the id");
  a->add_option("--description", o->description, "What tells this person apart (clothing, role)");
  CLI::App* r = sub("rename", "Change a person's name (--name) or id (--id, the annotations follow)", runRename);
  r->add_option("--person", o->person, "The person's id")->required();
  r->add_option("--id", o->id, "The new id");
  r->add_option("--name", o->name, "The new name (empty: show the id)")->each([o](const std::string&) { o->nameSet = true; });
  CLI::App* d = sub("describe", "Set a person's description", runDescribe);
  d->add_option("--person", o->person, "The person's id")->required();
  d->add_option("--description", o->description, "The description (empty clears it)")->required();
  CLI::App* m = sub("merge", "Make every annotation of one person another's (refused where both share a view)", runMerge);
  m->add_option("--person", o->person, "The person that goes")->required();
  m->add_option("--into", o->into, "The person that stays")->required();
  CLI::App* x = sub("remove", "Remove a person", runRemove);
  x->add_option("--person", o->person, "The person's id")->required();
  x->add_flag("--with-annotations", o->withAnnotations, "Also remove their annotations");
}

}  // namespace
MVREID_CLI_COMMAND(setupPersons);
}  // namespace mvreid::cli
