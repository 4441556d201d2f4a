// The scenarios, one factory each (the files named after their scene); hard_case.cpp lists them.
#pragma once

#include "hard/hard_case.hpp"

namespace dem::hard {

Scenario wedged_at_split_scenario();      // split_cases.cpp
Scenario sparse_split_scenario();         // split_cases.cpp
Scenario tall_pack_scenario();            // pack_cases.cpp
Scenario overlapping_start_scenario();    // pack_cases.cpp
Scenario polydisperse_contacts_scenario();  // pack_cases.cpp
Scenario driven_cell_scenario();          // driven_cell_cases.cpp
Scenario time_step_edge_scenario();       // time_step_cases.cpp
Scenario grazing_impacts_scenario();      // impact_cases.cpp
Scenario grains_on_axis_scenario();       // axis_cases.cpp
Scenario nonfinite_injection_scenario();  // injection_cases.cpp

}  // namespace dem::hard
