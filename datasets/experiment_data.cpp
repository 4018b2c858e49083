#include "datasets/experiment_data.h"

#include <algorithm>
#include <set>

#include "core/error.h"
#include "core/normalisation.h"
#include "datasets/folds.h"
#include "datasets/sbu_format.h"

namespace reactgan {

std::vector<Interaction> ExperimentData::all_training() const {
  std::vector<Interaction> out = train;
  out.insert(out.end(), validation.begin(), validation.end());
  return out;
}

std::vector<int> parse_class_list(const std::vector<std::string>& names) {
  std::vector<int> ids;
  for (const std::string& name : names) {
    const int id = sbu_format::class_id_from_name(name);
    if (id == 0) throw InputError("--classes: unknown class '" + name + "'");
    ids.push_back(id);
  }
  return ids;
}

ExperimentData prepare_experiment(const DataSource& source, const SplitOptions& split) {
  DatasetScan scan = load_data_source(source);
  ExperimentData data;
  data.skipped = scan.bad_files;
  std::set<int> present;
  for (const Interaction& interaction : scan.interactions) present.insert(interaction.label);
  const std::vector<int> wanted =
      split.classes.empty() ? sbu_format::paper_class_ids() : parse_class_list(split.classes);
  for (int id : wanted)
    if (present.count(id))
      data.class_ids.push_back(id);
    else if (!split.classes.empty())
      throw InputError("--classes: the data has no '" + sbu_format::class_name(id) + "' sequences");
  std::sort(data.class_ids.begin(), data.class_ids.end());
  if (data.class_ids.empty())
    throw InputError(scan.root + ": none of the requested classes are in the data");

  std::vector<Interaction> kept;
  int swapped = 0;
  for (Interaction& interaction : scan.interactions)
    if (std::count(data.class_ids.begin(), data.class_ids.end(), interaction.label)) {
      if (source.roles == Roles::actor_first) swapped += put_actor_first(interaction);
      normalise(interaction);
      kept.push_back(std::move(interaction));
    }
  Split held_out;
  if (split.subject > 0)
    held_out = split_leave_subject_out(kept, split.subject);
  else if (split.fold > 0)
    held_out = split_by_official_fold(kept, split.fold);
  else
    for (size_t i = 0; i < kept.size(); ++i) held_out.train.push_back(static_cast<int>(i));
  const Split carved = carve_validation(kept, held_out.train, split.validation_every);
  for (int i : carved.train) data.train.push_back(kept[i]);
  for (int i : carved.test) data.validation.push_back(kept[i]);
  for (int i : held_out.test) data.test.push_back(kept[i]);
  if (data.train.empty() || (data.test.empty() && (split.fold > 0 || split.subject > 0)))
    throw InputError(scan.root + ": the split leaves no training or no test sequences");
  std::string classes;
  for (int id : data.class_ids)
    classes += (classes.empty() ? "" : ", ") + sbu_format::class_name(id);
  data.description = source.describe() + "; " +
                     (split.subject > 0 ? "subject " + std::to_string(split.subject) + " held out"
                      : split.fold > 0  ? "fold " + std::to_string(split.fold) + " held out"
                                        : "every clip trains, none held out") +
                     "; " + std::to_string(data.train.size()) + " train, " +
                     std::to_string(data.validation.size()) + " validation, " +
                     std::to_string(data.test.size()) + " test sequences; classes: " + classes;
  if (source.roles == Roles::actor_first)
    data.description += "; " + std::to_string(swapped) + " with A and B swapped";
  return data;
}

}  // namespace reactgan
