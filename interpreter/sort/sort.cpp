#include "sort/sort.hpp"

#include <algorithm>
#include <set>
#include <unordered_map>

namespace csmp::sort {

namespace {

class Sorter {
  public:
    explicit Sorter(const std::vector<Node>& nodes)
        : nodes_(nodes), state_(nodes.size(), kNew), deps_(nodes.size()) {
        std::unordered_map<std::string, std::size_t> producer; // first producer of each name
        producer.reserve(nodes.size());
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            if (nodes[i].outputs_are_states) continue;
            for (const auto& o : nodes[i].outputs)
                producer.emplace(o, i);
        }
        // Each input's producer, looked up once: the walk below only follows indices.
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            deps_[i].reserve(nodes[i].inputs.size());
            for (const auto& in : nodes[i].inputs) {
                auto p = producer.find(in);
                if (p != producer.end()) deps_[i].push_back(p->second);
            }
        }
    }

    Result run() {
        std::vector<bool> read(nodes_.size(), false);
        for (std::size_t i = 0; i < nodes_.size(); ++i) {
            for (const std::size_t p : deps_[i]) {
                if (p != i) read[p] = true;
            }
        }
        for (std::size_t i = 0; i < nodes_.size(); ++i) {
            if (!read[i]) visit(i);
        }
        for (std::size_t i = 0; i < nodes_.size(); ++i)
            visit(i); // nodes only cycles reach
        return std::move(result_);
    }

  private:
    enum Mark { kNew, kOnStack, kPlaced };

    // Depth-first, with an explicit stack: a chain of 100,000 statements must not overflow
    // the call stack. Each frame remembers which input it examines next.
    void visit(std::size_t root) {
        if (state_[root] != kNew) return;
        std::vector<std::pair<std::size_t, std::size_t>> frames{{root, 0}};
        state_[root] = kOnStack;
        stack_.push_back(root);
        while (!frames.empty()) {
            auto& [s, next] = frames.back();
            const auto& deps = deps_[s];
            if (next < deps.size()) {
                const std::size_t dep = deps[next++];
                if (dep == s && nodes_[s].reads_own_outputs) continue; // memory, not a loop (D6)
                if (state_[dep] == kOnStack) {
                    record_loop(dep);
                } else if (state_[dep] == kNew) {
                    state_[dep] = kOnStack;
                    stack_.push_back(dep);
                    frames.emplace_back(dep, 0); // invalidates s/next: re-read at the loop top
                }
                continue;
            }
            state_[s] = kPlaced;
            result_.order.push_back(s);
            stack_.pop_back();
            frames.pop_back();
        }
    }

    void record_loop(std::size_t from) {
        // Each loop is reported; past this many, more are only the same mistake again, and
        // recording each (a copy of the stack) could cost time and memory quadratic in the deck.
        constexpr std::size_t kMaxLoops = 100;
        if (result_.loops.size() >= kMaxLoops) return;
        auto it = std::find(stack_.begin(), stack_.end(), from);
        std::vector<std::size_t> loop(it, stack_.end());
        std::set<std::size_t> key(loop.begin(), loop.end());
        if (seen_loops_.insert(key).second) result_.loops.push_back(std::move(loop));
    }

    const std::vector<Node>& nodes_;
    std::vector<Mark> state_;
    std::vector<std::vector<std::size_t>> deps_; // per node: the producers of its inputs, in order
    std::vector<std::size_t> stack_;
    std::set<std::set<std::size_t>> seen_loops_;
    Result result_;
};

} // namespace

Result sort_section(const std::vector<Node>& nodes) {
    return Sorter(nodes).run();
}

} // namespace csmp::sort
