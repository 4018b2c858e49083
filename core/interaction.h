#pragma once
// A two-person interaction: A acts, B reacts.
#include <string>
#include <utility>

#include "core/motion.h"

namespace reactgan {

struct Interaction {
  Motion a;                 // the active character
  Motion b;                 // the reacting character
  int label = 0;            // class id (SBU folder number, see class_name())
  std::string set_name;     // e.g. "s01s02"
  int subject_a = 0;        // from the set name: s01s02 -> 1
  int subject_b = 0;        //                            -> 2
  std::string sequence;     // e.g. "001"
  std::string source_path;  // the file it was read from
};

// A and B (and their subjects) trade places: the other person's view of the interaction.
inline void swap_people(Interaction& interaction) {
  std::swap(interaction.a, interaction.b);
  std::swap(interaction.subject_a, interaction.subject_b);
}

}  // namespace reactgan
