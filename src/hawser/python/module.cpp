// The `hawser` Python module (docs/user/python.md): the analysis layer in-process, results as
// objects with NumPy arrays and `to_dict()` giving the command line's JSON.

#include "hawser/python/bindings.hpp"

namespace hawser::python {

py::object to_python(const nlohmann::json& j) {
    using value_t = nlohmann::json::value_t;
    switch (j.type()) {
    case value_t::null:
        return py::none();
    case value_t::boolean:
        return py::bool_(j.get<bool>());
    case value_t::number_integer:
        return py::int_(j.get<std::int64_t>());
    case value_t::number_unsigned:
        return py::int_(j.get<std::uint64_t>());
    case value_t::number_float:
        return py::float_(j.get<double>());
    case value_t::string:
        return py::str(j.get_ref<const std::string&>());
    case value_t::array: {
        py::list list;
        for (const auto& item : j)
            list.append(to_python(item));
        return list;
    }
    case value_t::object: {
        py::dict dict;
        for (const auto& [key, item] : j.items())
            dict[py::str(key)] = to_python(item);
        return dict;
    }
    case value_t::binary:
    case value_t::discarded:
        break;
    }
    return py::none();
}

py::array_t<double> to_array(const std::vector<double>& values) {
    return py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
}

py::array_t<double> to_array(const std::vector<std::vector<double>>& rows, std::size_t columns) {
    py::array_t<double> a(
        {static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(columns)});
    auto view = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < rows.size(); ++i)
        for (std::size_t k = 0; k < columns; ++k)
            view(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(k)) =
                k < rows[i].size() ? rows[i][k] : 0.0;
    return a;
}

} // namespace hawser::python

PYBIND11_MODULE(hawser, m) {
    m.doc() = "hawser: static and dynamic analysis of moored vessels. SI units throughout "
              "(m, N, N m, kg, s, rad).";
    m.attr("__version__") = HAWSER_VERSION;
    hawser::python::bind_errors(m);
    hawser::python::bind_case(m);
    hawser::python::bind_lines(m);
    hawser::python::bind_statics(m);
    hawser::python::bind_dynamics(m);
    hawser::python::bind_lts(m);
    hawser::python::bind_assess(m);
    hawser::python::bind_optimise(m);
    hawser::python::bind_line_dynamics(m);
    hawser::python::bind_environment(m);
    hawser::python::bind_distances(m);
    hawser::python::bind_convert(m);
}
