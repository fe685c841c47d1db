// The 3D solver (solver3d.cpp): the same method as the 2D one in solver.cpp on a 3D DMDA, with
// the span-wise axis z horizontal and y vertical. Called by run_case for a case with
// domain.cells[2] > 1, after the case is checked and PETSc is up; the 2D path is untouched.
#pragma once

#include "capsize/cfd/solver.hpp"

namespace capsize::cfd {

RunSummary run_case_3d(const CaseOptions& options, const RunOptions& run);

}  // namespace capsize::cfd
