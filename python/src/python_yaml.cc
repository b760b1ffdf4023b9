#include "python_yaml.h"

#include <cmath>
#include <cstdlib>

#include "base/number_format.h"

namespace ppcbed::python {

py::object FromYaml(const YAML::Node& node) {
  if (node.IsSequence()) {
    py::list list;
    for (const auto& item : node) list.append(FromYaml(item));
    return list;
  }
  if (node.IsMap()) {
    py::dict dict;
    for (const auto& item : node) dict[py::str(item.first.Scalar())] = FromYaml(item.second);
    return dict;
  }
  const std::string& text = node.Scalar();
  if (node.Tag() != "!" && !text.empty()) {  // a quoted scalar is a string
    bool flag = false;
    if (YAML::convert<bool>::decode(node, flag)) return py::bool_(flag);
    char* end = nullptr;
    const long long whole = std::strtoll(text.c_str(), &end, 10);
    if (*end == '\0') return py::int_(whole);
    double number = 0;
    if (YAML::convert<double>::decode(node, number)) return py::float_(number);
  }
  return py::str(text);
}

std::string OverrideValue(const py::handle value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(value)) return py::str(value).cast<std::string>();
  if (py::isinstance<py::float_>(value) || py::hasattr(value, "dtype")) {
    if (py::hasattr(value, "ndim") && value.attr("ndim").cast<int>() > 0) {
      std::string text = "[";
      for (const py::handle item : value.attr("tolist")()) text += (text.size() > 1 ? ", " : "") + OverrideValue(item);
      return text + "]";
    }
    const double x = value.cast<double>();
    if (std::isnan(x)) return ".nan";
    if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
    return FormatDouble(x);
  }
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    std::string text = "{";
    for (const auto& [key, item] : value.cast<py::dict>()) {
      text += (text.size() > 1 ? ", " : "") + py::str(key).cast<std::string>() + ": " + OverrideValue(item);
    }
    return text + "}";
  }
  if (py::isinstance<py::sequence>(value)) {
    std::string text = "[";
    for (const py::handle item : value) text += (text.size() > 1 ? ", " : "") + OverrideValue(item);
    return text + "]";
  }
  throw py::type_error("a scenario value must be a number, a bool, a str or a list of them, not " +
                       py::str(py::type::of(value).attr("__name__")).cast<std::string>());
}

}  // namespace ppcbed::python
