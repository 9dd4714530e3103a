// The sort's reasons, as data: every statement of the OUTPUT VARIABLE SEQUENCE (INITIAL then
// DYNAMIC, in sorted order) with each name it reads and where that name's value comes from.
// `csmp explain` prints it as text (explain.hpp) and as a Graphviz graph.
//
// It is rebuilt from the model and the sort (sema), not from the lowered program, so a deck
// whose translation failed on an algebraic loop is explained too: the sort still placed every
// statement and kept the loops it found (sema::SortedModel::loops).
#pragma once

#include "pipeline/pipeline.hpp"

#include <string>
#include <vector>

namespace csmp::explain {

// Where the value of a name a statement reads comes from.
enum class Source {
    Computed,     // a statement of the same section, placed before the reader
    State,        // an integrator-type block's output: known at the start of a pass
    Memory,       // a loop-breaking memory block's output (ZHOLD, DELAY): known at the start
    OwnMemory,    // a procedural block reading its own output: its value from the last pass
    Initial,      // DYNAMIC reading a name INITIAL computes: known before DYNAMIC runs
    OtherSection, // computed only in a section that runs later (its last value, else 0)
    Data,         // PARAMETER, CONSTANT, INCON, TABLE
    Table,        // a FUNCTION table (AFGEN, NLFGEN)
    System,       // TIME, DELT, KEEP, FINTIM, ...
    Undefined,    // defined nowhere: CSMP sets it to zero
};

struct Input {
    std::string name;
    Source source = Source::Undefined;
    int producer = -1;   // node computing it (Computed, State, Memory, Initial), else -1
    std::string what;    // the block (INTGRL, ZHOLD), the data keyword (PARAMETER), ...
    diag::SourceLoc loc; // the data or FUNCTION card (Data, Table), or the computing
                         // statement outside the sequence (OtherSection)
    // Not read: it only keeps a NOSORT section in its written place (the section waits for
    // everything written before it, everything written after it for the section).
    bool order_only = false;
};

struct Node {
    sema::SectionKind section = sema::SectionKind::Dynamic;
    std::size_t statement = 0; // index into the section's statements
    const sema::Statement* st = nullptr;
    std::vector<Input> inputs;  // in order of first reading, each name once
    std::vector<int> consumers; // nodes that wait for one of its outputs (sequence order)
    int loop = -1;              // the algebraic loop it is in (index into Graph::loops), or -1
};

// An algebraic loop: nodes[i] waits for nodes[i+1] through links[i], and the last waits for
// the first through links.back().
struct Loop {
    sema::SectionKind section = sema::SectionKind::Dynamic;
    std::vector<int> nodes;
    std::vector<std::string> links;
};

// producer -> consumer through `name`.
struct Edge {
    int from = 0, to = 0;
    std::string name;
    bool start_known = false; // a state or memory output: known at the start of the pass
    bool loop = false;        // one link of an algebraic loop
};

struct Graph {
    std::vector<Node> nodes; // the OUTPUT VARIABLE SEQUENCE: node i is its (i+1)th statement
    std::vector<Edge> edges; // in the order of the consumers, then of their inputs
    std::vector<Loop> loops;
};

Graph build_graph(const pipeline::Translation& t);

} // namespace csmp::explain
