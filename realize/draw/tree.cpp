// drawFormTree through Graphviz's cgraph and gvc libraries (layout `dot`).
#include <graphviz/gvc.h>

#include <memory>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/expression.hpp"
#include "lfrc/realize/draw/draw.hpp"
#include "lfrc/realize/export/blocks.hpp"
#include "lfrc/realize/export/escape.hpp"
#include "lfrc/realize/export/output_file.hpp"

namespace lfrc::realize {

namespace {

std::string extensionOf(const std::string& path) {
    const auto dot = path.rfind('.');
    return dot == std::string::npos ? "" : path.substr(dot + 1);
}

// What a node does, in the notation of [Hecker, §2.3].
std::string operation(const reduce::Form& f) {
    using Kind = reduce::Form::Kind;
    const auto [rows, cols] = reduce::formSize(f);
    const std::string size = std::to_string(rows) + "x" + std::to_string(cols);
    switch (f.kind) {
        case Kind::Entries: {
            // Small leaves in full, operands in canonical order (GiNaC's own order varies by run).
            std::string text = "[";
            for (unsigned i = 0; i < f.entries.rows(); ++i)
                for (unsigned j = 0; j < f.entries.cols(); ++j)
                    text += (j ? ", " : i ? "; " : "") + cas::toText(f.entries(i, j));
            text += "]";
            return text.size() <= 60 ? text : "entries " + size + " (as written)";
        }
        case Kind::Constant: return "constant " + size;
        case Kind::Sum: return "sum";
        case Kind::Product: return "product";
        case Kind::Columns: return "[ . . ] columns";
        case Kind::Rows: return "[ . ; . ] rows";
        case Kind::Inverse: return "inverse";
        case Kind::ScalarIdentity: return "times I_" + std::to_string(f.size);
        case Kind::LeftFraction: return "D^-1 N (left fraction)";
        case Kind::RightFraction: return "N D^-1 (right fraction)";
    }
    return "?";
}

struct Drawing {
    Agraph_t* graph;
    const cas::Model& model;
    std::vector<GiNaC::symbol> symbols;
    int nodes = 0;
};

Agnode_t* addNode(Drawing& d, const reduce::Form& f) {
    const auto order = reduce::writtenOrder(f, d.symbols);
    long total = 0;
    for (long x : order) total += x;
    std::string name = "n" + std::to_string(d.nodes++);
    Agnode_t* node = agnode(d.graph, name.data(), 1);
    std::string label = graphvizLabel(operation(f)) + "\norder " + std::to_string(total) +
                        (total ? " " + graphvizLabel(blocksText(d.model, order, true)) : "");
    agsafeset(node, const_cast<char*>("label"), label.data(), const_cast<char*>(""));
    const bool leaf = f.kind == reduce::Form::Kind::Entries || f.kind == reduce::Form::Kind::Constant;
    agsafeset(node, const_cast<char*>("fillcolor"), const_cast<char*>(leaf ? "#dbe9f6" : "#f6e7cf"),
              const_cast<char*>(""));
    for (const auto& part : f.parts) agedge(d.graph, node, addNode(d, part), nullptr, 1);
    return node;
}

}  // namespace

void drawFormTree(const reduce::Form& form, const cas::Model& model, const std::string& method,
                  const std::string& path) {
    const std::string format = extensionOf(path);
    if (format != "svg" && format != "png" && format != "pdf" && format != "dot")
        throw InputError("--tree '" + path + "': the extension must be .svg, .png, .pdf or .dot");
    std::unique_ptr<GVC_t, int (*)(GVC_t*)> context(gvContext(), gvFreeContext);
    std::unique_ptr<Agraph_t, int (*)(Agraph_t*)> graph(agopen(const_cast<char*>("form"), Agdirected, nullptr),
                                                        agclose);
    agattr(graph.get(), AGRAPH, const_cast<char*>("label"),
           const_cast<char*>(graphvizLabel("the rewritten form of " + model.name() + " by " + method +
                                           ", each node with its order per parameter")
                                 .c_str()));
    agattr(graph.get(), AGNODE, const_cast<char*>("shape"), const_cast<char*>("box"));
    agattr(graph.get(), AGNODE, const_cast<char*>("style"), const_cast<char*>("rounded,filled"));
    agattr(graph.get(), AGNODE, const_cast<char*>("fontname"), const_cast<char*>("Helvetica"));
    agattr(graph.get(), AGNODE, const_cast<char*>("fillcolor"), const_cast<char*>("white"));
    Drawing d{graph.get(), model, model.symbols()};
    addNode(d, form);
    if (gvLayout(context.get(), graph.get(), "dot") != 0) throw NumericalError("Graphviz could not lay out the tree");
    // Rendered in memory and written by lfrc (atomically): Graphviz's own writing does not report a
    // missing directory or a full disk.
    char* data = nullptr;
    unsigned int length = 0;
    const int rendered = gvRenderData(context.get(), graph.get(), format.c_str(), &data, &length);
    gvFreeLayout(context.get(), graph.get());
    std::unique_ptr<char, void (*)(char*)> owned(data, gvFreeRenderData);
    if (rendered != 0 || !data) throw InputError("--tree: Graphviz could not render '" + path + "' as " + format);
    writeFileAtomically(path, std::string(data, length));
}

}  // namespace lfrc::realize
