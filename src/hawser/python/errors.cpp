// hawser's errors as Python exceptions (architecture.md "Errors"): InputError with its location,
// NotApplicable, ConvergenceError with the solver's numbers, InternalError for a bug.

#include <exception>

#include "hawser/core/error.hpp"
#include "hawser/python/bindings.hpp"

namespace hawser::python {

namespace {

/// The exception classes, made once when the module is imported.
struct ErrorClasses {
    py::object input;
    py::object not_applicable;
    py::object convergence;
    py::object internal;
};

/// Never destroyed: a Python object released after the interpreter has finalised would crash
/// the process at exit.
ErrorClasses& error_classes() {
    static auto* classes = new ErrorClasses;
    return *classes;
}

/// Raises an instance of `cls` with `message` and the attributes `fields` in Python.
void raise(const py::object& cls, const std::string& message, const py::dict& fields) {
    py::object error = cls(message);
    for (const auto& [name, value] : fields)
        py::setattr(error, name, value);
    PyErr_SetObject(cls.ptr(), error.ptr());
}

void translate(std::exception_ptr p) {
    const ErrorClasses& classes = error_classes();
    try {
        if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
        const SourceLocation& at = e.where();
        py::dict fields;
        fields["file"] = at.file.empty() ? py::object(py::none()) : py::str(at.file);
        fields["line"] = at.line == 0 ? py::object(py::none()) : py::int_(at.line);
        fields["column"] = at.column == 0 ? py::object(py::none()) : py::int_(at.column);
        fields["field"] = at.field.empty() ? py::object(py::none()) : py::str(at.field);
        fields["message"] = py::str(e.what());
        raise(classes.input, e.describe(), fields);
    } catch (const ConvergenceError& e) {
        py::dict fields;
        fields["solver"] = e.solver();
        fields["iterations"] = e.iterations();
        fields["residual"] = e.residual();
        raise(classes.convergence, e.what(), fields);
    } catch (const NotApplicable& e) {
        raise(classes.not_applicable, e.what(), py::dict());
    } catch (const InternalError& e) {
        raise(classes.internal, e.what(), py::dict());
    }
}

} // namespace

void bind_errors(py::module_& m) {
    ErrorClasses& classes = error_classes();
    const auto make = [&](const char* name, PyObject* parent, const char* doc) {
        py::object cls = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
            (std::string("hawser.") + name).c_str(), doc, parent, nullptr));
        m.attr(name) = cls;
        return cls;
    };
    classes.input = make("InputError",
                         PyExc_ValueError,
                         "Bad input: a file, a case-file key or an argument. str() is "
                         "'file:line:column: error: message'; the attributes file, line, "
                         "column and field locate it (None when unknown), message is the bare "
                         "message.");
    classes.not_applicable = make("NotApplicable",
                                  PyExc_RuntimeError,
                                  "The chosen method of calculation does not apply to the input.");
    classes.convergence = make("ConvergenceError",
                               PyExc_RuntimeError,
                               "A solver an analysis depends on stopped short of its tolerance; "
                               "attributes solver, iterations and residual.");
    classes.internal = make("InternalError",
                            PyExc_RuntimeError,
                            "A broken invariant: a bug in hawser, not in the input.");
    py::register_exception_translator(translate);
}

} // namespace hawser::python
