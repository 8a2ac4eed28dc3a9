// What an eomgen::api::Result holds (include/eomgen/result.hpp): the loaded model
// and its derivation, and the translation of the engine's exceptions into
// eomgen::api::Error at the API's boundary.
#pragma once

#include <exception>
#include <utility>

#include "dynamics/equations.hpp"
#include "eomgen/result.hpp"
#include "model/model.hpp"

namespace eomgen::api {

struct Result::State {
    Model model;
    Dynamics dynamics;
};

/// f() with every std::exception it throws turned into an Error with the same what().
template <class F>
auto rethrow_as_api_error(F&& f) -> decltype(f()) {
    try {
        return std::forward<F>(f)();
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw Error(e.what());
    }
}

}  // namespace eomgen::api
