#include "frames.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "io/open_trajectory.h"
#include "schema/analysis_options.h"
#include "errors.h"
#include "keyword_options.h"

namespace drumseg::python {
namespace {

namespace py = pybind11;
using io::Frame;
using io::FrameSource;
using io::GrainTable;

struct PyFrame {
  std::shared_ptr<const Frame> frame;
  std::shared_ptr<const GrainTable> grains;
};

// A read-only 1-D view of `values`, kept alive by `owner`.
template <class T>
py::array view(const std::vector<T>& values, py::handle owner) {
  py::array a(py::dtype::of<T>(), {static_cast<py::ssize_t>(values.size())}, {static_cast<py::ssize_t>(sizeof(T))},
              values.data(), owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

py::array_t<double> columns3(const std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& c) {
  const auto n = static_cast<py::ssize_t>(a.size());
  py::array_t<double> out({n, py::ssize_t{3}});
  auto w = out.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    w(i, 0) = a[k];
    w(i, 1) = b[k];
    w(i, 2) = c[k];
  }
  return out;
}

const char* format_name(io::FileFormat f) {
  return io::to_string(f);
}

class Trajectory {
 public:
  Trajectory(const std::string& path, const py::kwargs& kwargs) : path_(path) {
    const auto vm = parse_keywords(kwargs, analysis::reader_options());
    const io::DumpOptions dump = analysis::dump_options_from(vm);
    check_readable(path);
    format_ = format_name(io::detect_format(path));
    py::gil_scoped_release nogil;
    source_ = io::open_frames(path, dump, python_warnings());
    grains_ = std::make_shared<const GrainTable>(source_->grains());
  }

  PyFrame next() {
    if (!source_) throw py::stop_iteration();
    auto frame = std::make_shared<Frame>();
    bool more = false;
    {
      py::gil_scoped_release nogil;
      more = source_->next(*frame);
    }
    if (!more) {
      source_.reset();
      throw py::stop_iteration();
    }
    return PyFrame{std::move(frame), grains_};
  }

  py::tuple time_range() {
    if (!source_) throw std::invalid_argument(path_ + ": the trajectory is closed");
    io::TimeRange r;
    {
      py::gil_scoped_release nogil;
      r = source_->time_range();
    }
    return py::make_tuple(r.first, r.last, r.frames);
  }

  void close() { source_.reset(); }
  const std::string& path() const { return path_; }
  const std::string& format() const { return format_; }
  const std::shared_ptr<const GrainTable>& grains() const { return grains_; }

 private:
  std::string path_, format_;
  std::unique_ptr<FrameSource> source_;
  std::shared_ptr<const GrainTable> grains_;
};

const PyFrame& self_frame(py::handle self) { return self.cast<const PyFrame&>(); }

}  // namespace

void bind_frames(py::module_& m) {
  py::class_<PyFrame>(m, "Frame",
                      "One instant of the bed in the drum frame (x horizontal, y along the axis, z up from the "
                      "drum's bottom), SI units; arrays are indexed like the file's grain table.")
      .def_property_readonly("step", [](py::handle s) { return self_frame(s).frame->step; })
      .def_property_readonly("time", [](py::handle s) { return self_frame(s).frame->time; }, "[s]")
      .def_property_readonly("phase", [](py::handle s) { return self_frame(s).frame->phase; },
                             "psi = 2 pi f t + psi0 mod 2 pi [rad]")
      .def_property_readonly("drum_position", [](py::handle s) { return self_frame(s).frame->drum_position; },
                             "z_vib [m]")
      .def_property_readonly("drum_velocity", [](py::handle s) { return self_frame(s).frame->drum_velocity; },
                             "z_vib' [m/s]")
      .def_property_readonly("x", [](py::handle s) { return view(self_frame(s).frame->x, s); })
      .def_property_readonly("y", [](py::handle s) { return view(self_frame(s).frame->y, s); })
      .def_property_readonly("z", [](py::handle s) { return view(self_frame(s).frame->z, s); })
      .def_property_readonly("vx", [](py::handle s) { return view(self_frame(s).frame->vx, s); })
      .def_property_readonly("vy", [](py::handle s) { return view(self_frame(s).frame->vy, s); })
      .def_property_readonly("vz", [](py::handle s) { return view(self_frame(s).frame->vz, s); })
      .def_property_readonly("vz_lab", [](py::handle s) { return view(self_frame(s).frame->vz_lab, s); },
                             "lab-frame vertical velocity [m/s]")
      .def_property_readonly("positions",
                             [](py::handle s) {
                               const Frame& f = *self_frame(s).frame;
                               return columns3(f.x, f.y, f.z);
                             }, "(N, 3) array of x, y, z [m]")
      .def_property_readonly("velocities",
                             [](py::handle s) {
                               const Frame& f = *self_frame(s).frame;
                               return columns3(f.vx, f.vy, f.vz);
                             }, "(N, 3) array of vx, vy, vz [m/s], drum frame")
      .def_property_readonly("id", [](py::handle s) { return view(self_frame(s).grains->id, s); })
      .def_property_readonly("species", [](py::handle s) { return view(self_frame(s).grains->species, s); },
                             "drumseg.LIGHT or drumseg.HEAVY")
      .def_property_readonly("radius", [](py::handle s) { return view(self_frame(s).grains->radius, s); }, "[m]")
      .def_property_readonly("mass", [](py::handle s) { return view(self_frame(s).grains->mass, s); },
                             "[kg]; NaN when the file has none")
      .def("__len__", [](const PyFrame& f) { return f.frame->size(); })
      .def("__repr__", [](const PyFrame& f) {
        return "<drumseg.Frame step " + std::to_string(f.frame->step) + ", t = " + std::to_string(f.frame->time) +
               " s, " + std::to_string(f.frame->size()) + " grains>";
      });

  py::class_<Trajectory>(m, "Trajectory", "An open trajectory file; iterate over it for its frames.")
      .def_property_readonly("path", &Trajectory::path)
      .def_property_readonly("format", &Trajectory::format, "'drumseg-hdf5' or 'lammps-dump'")
      .def("time_range", &Trajectory::time_range, "(first time [s], last time [s], number of frames)")
      .def("close", &Trajectory::close)
      .def("__iter__", [](py::object self) { return self; })
      .def("__next__", &Trajectory::next)
      .def("__enter__", [](py::object self) { return self; })
      .def("__exit__", [](Trajectory& t, py::args) { t.close(); });

  m.def(
      "open", [](const std::string& path, const py::kwargs& kwargs) { return Trajectory(path, kwargs); },
      py::arg("path"),
      "open(path, **reader_options) -> Trajectory, an iterator of Frame objects.\n\n"
      "path: a drumseg HDF5 trajectory or a LAMMPS / LIGGGHTS text dump (plain or gzip).\n"
      "reader_options: the trajectory reader options of `drumseg analyze --help`, '-' written '_'\n"
      "(dt=1e-5, heavy_types=[2], drum_centre=(0, 0.01, 0.05), frame='drum', ...); they apply to dumps.\n"
      "Raises ValueError for bad options, OSError for a file that cannot be read.");
}

}  // namespace drumseg::python
