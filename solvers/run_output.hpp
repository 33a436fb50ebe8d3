#pragma once
// What a run writes while it goes: series.csv rows, VTK files, checkpoints and the
// progress line. Columns of series.csv are documented in doc/output.md.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "engine.hpp"
#include "kerf/io/checkpoint.hpp"
#include "kerf/io/series_writer.hpp"
#include "kerf/io/vtk_output.hpp"
#include "kerf/setup/simulation.hpp"

namespace kerf {

class RunOutput {
 public:
  /// resume_step < 0 for a fresh run.
  RunOutput(Simulation& sim, Engine& engine, const std::filesystem::path& out, std::int64_t resume_step,
            std::string deck_yaml);

  /// Call after every step (and once before the first): writes what is due.
  void after_step(bool progress_due);
  void write_checkpoint_now(const std::filesystem::path& file);
  void write_final();  ///< last series row (if not just written), VTK, checkpoint
  void print_progress();

  struct MeanForces {
    std::vector<Vec3> force, torque;  ///< per surface, mean over all series rows so far
  };
  /// Mean tool force over the window of rows with step in (from, to] (rank 0 values).
  const std::vector<std::vector<double>>& rows() const { return rows_; }
  const std::vector<std::string>& columns() const { return series_.columns(); }

 private:
  void write_series_row();
  /// Collective: every rank's breaks since the last call to rank 0, into cracks.csv (in
  /// step, gid order: the same file on any rank count) and the crack log for VTK.
  void write_cracks();
  /// Rank 0 on restart: the breaks up to the checkpoint step, from cracks.csv.
  void load_crack_log(std::int64_t up_to_step);
  void write_vtk();
  void write_fluid_vtk();
  std::vector<std::string> series_columns() const;
  /// This rank's cells of a pore-water field (darcy mode).
  GridBlock cell_block(FluidField field, const std::string& name) const;
  /// The oscillation watch's state (three fields), once it has one.
  void append_watch_blocks(std::vector<GridBlock>& grids) const;

  Simulation& sim_;
  Engine& engine_;
  std::filesystem::path out_;
  std::string deck_yaml_;
  SeriesWriter series_;
  SeriesWriter cracks_;
  std::vector<CrackEvent> crack_log_;  ///< rank 0: every break of the run so far
  VtkOutput vtk_;
  std::vector<std::vector<double>> rows_;
  std::int64_t last_row_step_ = -1;
  std::int64_t first_step_ = 0;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace kerf
