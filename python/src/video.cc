// kicker._kicker.VideoWriter: frames from render() to an .mp4 or .avi file
// through env/sim's VideoWriter (OpenCV), so that a Python loop can film the
// table without a video package of its own.
#include <pybind11/numpy.h>

#include "bindings.h"
#include "kicker/env/sim/video_writer.h"

namespace kicker::python {

namespace py = pybind11;

void bind_video(py::module_& m) {
  py::class_<VideoWriter>(m, "VideoWriter", "frames (H, W, 3) uint8 RGB to a video; the file appears on close()")
      .def(py::init<const std::string&, double, int, int>(), py::arg("file"), py::arg("fps"), py::arg("width"),
           py::arg("height"))
      .def(
          "write",
          [](VideoWriter& w, const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& frame) {
            if (frame.ndim() != 3 || frame.shape(2) != 3)
              throw std::invalid_argument("VideoWriter.write: the frame must have shape (H, W, 3)");
            Image img;
            img.height = static_cast<int>(frame.shape(0));
            img.width = static_cast<int>(frame.shape(1));
            img.rgb.assign(frame.data(), frame.data() + frame.size());
            py::gil_scoped_release release;
            w.write(img);
          },
          py::arg("frame"))
      .def("close", &VideoWriter::close)
      .def_property_readonly("frames", &VideoWriter::frames)
      .def("__enter__", [](VideoWriter& w) -> VideoWriter& { return w; }, py::return_value_policy::reference)
      .def("__exit__", [](VideoWriter& w, py::args) { w.close(); });
}

}  // namespace kicker::python
