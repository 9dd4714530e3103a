#include "run/sample_timing.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <optional>
#include <set>
#include <unordered_map>

namespace csmp::run {

namespace {

// A slot's value before the run, when the deck fixes it: a number written in the deck, or a
// data value of this run. Anything computed is unknown here.
class KnownValues {
  public:
    explicit KnownValues(const lower::LoweredModel& lm) : lm_(lm) {
        for (const auto& [name, slot] : lm.slots)
            name_of_.emplace(slot, name);
    }
    [[nodiscard]] std::optional<double> value(lower::Slot s, const RunConfig& rc) const {
        if (std::binary_search(lm_.constants.begin(), lm_.constants.end(), s))
            return lm_.initial_values[s];
        auto it = name_of_.find(s);
        if (it == name_of_.end()) return std::nullopt;
        auto d = rc.data.find(it->second);
        if (d == rc.data.end()) return std::nullopt;
        return d->second;
    }

  private:
    const lower::LoweredModel& lm_;
    std::unordered_map<lower::Slot, std::string> name_of_;
};

} // namespace

void check_sample_timing(const lower::LoweredModel& lm, const std::vector<RunConfig>& runs,
                         diag::Sink& sink) {
    const KnownValues known(lm);
    std::set<std::pair<std::uint32_t, std::string>> said; // a family warns once per text
    auto check = [&](const lower::SwitchSite& site, const RunConfig& rc) {
        if (!site.block || !site.block->fixed_step) return;
        const bool lands = rc.exact_samples && site.fn && rc.method->scheme == Scheme::RungeKutta;
        if (lands) return; // the step lands on its instants
        double args[8];    // NaN: computed, only the run knows it (the check then passes)
        std::fill(std::begin(args), std::end(args), std::nan(""));
        for (std::size_t k = 0; k < site.args.size() && k < 8; ++k)
            args[k] = known.value(site.args[k], rc).value_or(std::nan(""));
        std::string why = site.block->fixed_step(args, rc.timing.delt, rc.timing.fintim);
        if (why.empty()) return;
        why += fmt::format(" (METHOD {}{})", rc.method->name,
                           runs.size() > 1 ? fmt::format(", run {}", rc.number) : "");
        const auto& st = lm.statements[site.statement];
        if (said.emplace(site.statement, why.substr(0, why.find(" (METHOD"))).second)
            sink.warning(st.loc, why, st.card);
    };
    for (const auto& rc : runs) {
        if (!rc.method || rc.method->kind != StepKind::Fixed) continue;
        for (const auto& site : lm.switches)
            check(site, rc);
        for (const auto& site : lm.step_caps)
            if (!site.fn) check(site, rc); // a switching one was checked above
    }
}

} // namespace csmp::run
