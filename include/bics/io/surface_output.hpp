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
  /// dir: the run directory. resume_time >= 0 continues an existing run.h5, dropping frames later
  /// than resume_time; otherwise run.h5 and run.xmf are created anew. units: written as attributes.
  SurfaceWriter(const std::string& dir, int p, double resume_time, const std::string& length_unit,
                const std::string& time_unit);
  /// Appends a frame and rewrites run.xmf.
  void write(double time, int step, const std::vector<sh::ShVector>& shapes);

 private:
  void write_xmf() const;
  std::string dir_;
  int p_;
  int npts_ = 0, nquads_ = 0;
  struct Frame {
    std::string name;
    double time;
    int cells;
  };
  std::vector<Frame> frames_;
};

}  // namespace bics::io
