#include "commands.hpp"
#include "kerf/core/deck.hpp"
#include "kerf/core/error.hpp"
#include "kerf/core/log.hpp"
#include "kerf/setup/build_simulation.hpp"
#include "kerf/setup/deck_schema.hpp"
#include "sample_preparation.hpp"

namespace kerf {

int prepare_command(const PrepareOptions& opts) {
  Comm comm(MPI_COMM_WORLD);
  const Deck deck = Deck::load(opts.deck, opts.overrides, run_deck_schema());
  Simulation sim;
  configure_simulation(deck, comm, sim);
  if (deck.root().sub("particles").str("source") != "generate")
    throw InputError("particles.source", "kerf prepare needs particles.source: generate");
  const std::filesystem::path file = opts.out;
  if (file.extension() != ".h5")
    throw InputError("--out", "the bed file must end in .h5 (got '" + opts.out + "')");
  prepare_bed(deck, sim);
  if (comm.root() && file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  comm.barrier();
  YAML::Emitter e;
  e << deck.resolved()["particles"];
  save_bed(sim, file, e.c_str());
  log::info("bed written to " + file.string() + "; use it with particles.file: " + file.string());
  return kExitOk;
}

}  // namespace kerf
