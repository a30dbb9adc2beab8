#pragma once
// Cell surfaces for visualization: DIR/run.h5 holds, per output frame, every cell's surface as a
// quadrilateral mesh (the order-p grid's rings, closed at the poles by quadrilaterals with a
// repeated pole vertex); DIR/run.xmf (XDMF 3, relative paths into run.h5) lets ParaView or VisIt
// open it as a time series. Written by one rank (the caller gathers the shapes).
#include <string>
#include <vector>

#include "bics/sh/coeffs.hpp"

namespace bics::io {

class SurfaceWriter {
 public:
  /// dir: the run directory. resume_time >= 0 (in the file's time unit) continues an existing
  /// run.h5, dropping frames later than resume_time; otherwise run.h5 and run.xmf are created anew.
  /// units: written as attributes; points are multiplied by length_scale and times by time_scale
  /// (the file's units per the solver's R and 1/shear_rate).
  SurfaceWriter(const std::string& dir, int p, double resume_time, const std::string& length_unit,
                const std::string& time_unit, double length_scale = 1.0, double time_scale = 1.0);
  /// Appends a frame (time in the solver's unit) and rewrites run.xmf.
  void write(double time, int step, const std::vector<sh::ShVector>& shapes);

 private:
  void write_xmf() const;
  std::string dir_;
  int p_;
  double length_scale_ = 1.0, time_scale_ = 1.0;
  int npts_ = 0, nquads_ = 0;
  struct Frame {
    std::string name;
    double time;
    int cells;
  };
  std::vector<Frame> frames_;
};

}  // namespace bics::io
