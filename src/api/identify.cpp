// eomgen::api::identify (include/eomgen/identify.hpp), as `eomgen identify` runs it.
#include "eomgen/identify.hpp"

#include "api/state.hpp"
#include "dynamics/base_parameters.hpp"
#include "dynamics/identification.hpp"
#include "dynamics/measurements.hpp"
#include "dynamics/regressor.hpp"
#include "emitters/identification_json.hpp"
#include "emitters/identification_summary.hpp"
#include "model/input_file.hpp"
#include "simplification/canonical_order.hpp"
#include "simplification/ginac_syntax.hpp"
#include "simplification/inexact_numbers.hpp"
#include "simulation/value_parser.hpp"

namespace eomgen::api {

IdentifyReport identify(const LoadedModel& loaded, const std::string& data_path, const IdentifyOptions& options) {
    const Model& model = loaded.state().model;
    return rethrow_as_api_error(loaded.state().path, [&] {
        GiNaC::Digits = working_digits;
        if (model.dof() == 0) throw std::invalid_argument(model.name + " has no moving joints to identify");
        const std::vector<std::string> names = model.coordinate_names();
        const Measurements data =
            parse_measurements(read_input_file(data_path, kMaxDataFileBytes, "data file"), data_path, names);

        const std::vector<double> values = run_parameter_values(model, options.set);
        IdentificationOptions fit;
        if (!options.weights.empty()) fit.joint_weights = ValueParser(model, values).list("--weights", options.weights);
        fit.reweight = options.reweight;
        if (!fit.joint_weights.empty() && fit.reweight)
            throw std::invalid_argument("--weights and --reweight exclude each other");

        const Regressor r = standard_regressor(model);
        const BaseParameters b = base_parameters(model, r);
        IdentifyReport report;
        Identification id;
        try {
            id = eomgen::identify(BaseRegressorEvaluator(model, b, values), data, fit);
        } catch (const NotIdentifiable& e) {
            report.text = not_identifiable_text(model.name, b, e, data_path);
            return report;
        }
        report.identified = true;
        report.text = identification_summary(model.name, b, id, data, data_path, names,
                                             !fit.joint_weights.empty() || fit.reweight);
        report.json = identification_json(b, id, data, names);
        CanonicalOrder order;
        GinacSyntax str(order);
        for (size_t k = 0; k < b.parameters.size(); ++k) {
            const int kk = static_cast<int>(k);
            report.base_parameters.push_back(str(b.parameters[k]));
            report.estimate.push_back(id.estimate[kk]);
            report.standard_deviation.push_back(id.std[kk]);
        }
        report.condition_number = id.condition_number;
        report.residual_rms = id.residual_rms;
        report.samples = id.samples;
        return report;
    });
}

}  // namespace eomgen::api
