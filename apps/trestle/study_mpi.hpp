#pragma once
// `mpirun -np N trestle study STUDY --out DIR`: the cases of one study spread over N processes
// (on one machine or many), with the tables of `trestle study --jobs N`, byte for byte.
//
// Rank 0 owns the outputs (study_session.hpp): it reads the study, claims DIR/NAME, writes the
// case decks, hands out the cases one at a time to whichever rank asks (dynamic scheduling,
// so that a slow case holds up nobody; a worker keeps one spare case in hand but for the last
// few cases, so that it never waits for a message between two cases), writes every outcome to its file as it comes and,
// at the end, the tables. The other ranks read the study and the case decks rank 0 wrote:
// DIR must be on a file system every rank sees. A signal to any rank stops every rank at the
// end of its current time step; the cases that finished are in the table (docs/cluster.md).

#include "core/input_limits.hpp"
#include "core/registries.hpp"
#include "study_session.hpp"

namespace trestle::app {

// True when this process is one rank of an MPI launch: its environment has the rank that
// mpirun/mpiexec (OMPI_COMM_WORLD_RANK), a PMIx launcher (PMIX_RANK) or SLURM's srun with
// PMI-2 (PMI_RANK) gives it. Plain runs do not initialise MPI at all.
bool launched_by_mpi();
// False in a build without MPI (TRESTLE_MPI=OFF, or no MPI found).
bool built_with_mpi();

// Runs the study as one rank of the launch; returns this rank's exit status. Without MPI in
// the build, throws InputError saying so.
int run_study_on_ranks(const StudyOptions& options, const Registries& registries, const InputLimits& limits);

}  // namespace trestle::app
