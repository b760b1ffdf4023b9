#include "bindings.h"

#include "base/error.h"
#include "loop/controller_failure.h"

namespace ppcbed::python {

namespace py = pybind11;

namespace {

PyObject* NewError(py::module_& m, const char* name, PyObject* base, const char* doc) {
  const std::string qualified = std::string("ppcbed.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr);
  if (type == nullptr) throw py::error_already_set();
  m.attr(name) = py::reinterpret_borrow<py::object>(type);
  return type;
}

}  // namespace

void BindErrors(py::module_& m) {
  // Created once and kept for the translator (the module holds a reference too).
  static PyObject* const input = NewError(m, "InputError", PyExc_ValueError,
                                          "Bad input: a scenario, a value, a file or a folder; the message names it.");
  static PyObject* const model = NewError(m, "ModelError", input, "An MJCF model MuJoCo refused, or a MuJoCo error.");
  static PyObject* const io = NewError(m, "IoError", PyExc_OSError, "A file that could not be read or written.");
  static PyObject* const render =
      NewError(m, "RenderError", PyExc_RuntimeError, "No GL context, no video encoder, or a video that failed.");
  static PyObject* const controller = NewError(m, "ControllerError", PyExc_RuntimeError,
                                               "A Python controller raised; the run ended there and kept its files.");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& error) {
      PyObject* type = input;
      switch (error.kind()) {
        case Error::Kind::kInput: type = input; break;
        case Error::Kind::kModel: type = model; break;
        case Error::Kind::kIo: type = io; break;
        case Error::Kind::kRender: type = render; break;
      }
      PyErr_SetString(type, error.what());
    } catch (const ControllerFailure& failure) {
      PyErr_SetString(controller, failure.what());
    }
  });
}

}  // namespace ppcbed::python
