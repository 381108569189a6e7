#include "lfrc/realize/driver/result_text.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/rational.hpp"

namespace lfrc::realize {

namespace {

// Tokens separated by spaces; a text (or bytes) as its length, a colon and itself.
class Writer {
public:
    void number(double x) {
        char b[40];
        std::snprintf(b, sizeof b, "%a ", x);
        out_ += b;
    }
    void integer(long long x) { out_ += std::to_string(x) + " "; }
    void text(std::string_view t) {
        out_ += std::to_string(t.size()) + ":";
        out_ += t;
        out_ += ' ';
    }
    void rational(const cas::Rational& x) { text(cas::text(x)); }
    template <class S>
    void lfr(const BasicLfr<S>& a) {
        integer(a.rows());
        integer(a.cols());
        integer(static_cast<long long>(a.blocks().size()));
        for (const auto& b : a.blocks())
            integer(static_cast<int>(b.kind)), integer(b.param), integer(b.copy), integer(b.size);
        if constexpr (std::is_same_v<S, double>) {
            // M as its bytes: exact, and fast (in hexadecimal text an order-1091 row took a tenth of its time).
            text(std::string_view(reinterpret_cast<const char*>(a.M().data()), sizeof(double) * a.M().size()));
        } else {
            for (Index k = 0; k < a.M().size(); ++k) rational(a.M().data()[k]);
        }
    }
    void check(const Verification& v) {
        number(v.maxAbsoluteError), number(v.maxRelativeError), integer(v.samples), integer(v.replaced);
        number(v.tolerance), integer(v.passed), text(v.failure);
    }
    void symbols(const std::vector<GiNaC::symbol>& list) {
        integer(static_cast<long long>(list.size()));
        for (const auto& s : list) text(s.get_name());
    }
    void form(const reduce::Form& f) {
        integer(static_cast<int>(f.kind));
        integer(f.size);
        // The entries as a GiNaC archive: exact, symbols by name.
        GiNaC::archive archived;
        archived.archive_ex(f.entries, "entries");
        std::ostringstream entries;
        entries << archived;
        text(entries.str());
        integer(f.constant.rows());
        integer(f.constant.cols());
        text(std::string_view(reinterpret_cast<const char*>(f.constant.data()), sizeof(double) * f.constant.size()));
        integer(f.exactConstant.has_value());
        if (f.exactConstant) {
            integer(f.exactConstant->rows());
            integer(f.exactConstant->cols());
            for (Index k = 0; k < f.exactConstant->size(); ++k) rational(f.exactConstant->data()[k]);
        }
        integer(static_cast<long long>(f.parts.size()));
        for (const auto& part : f.parts) form(part);
    }
    std::string take() { return std::move(out_); }

private:
    std::string out_;
};

class Reader {
public:
    Reader(std::string_view in, const cas::Model& model) : in_(in) {
        for (const auto& s : model.symbols()) known_.emplace(s.get_name(), s);
    }
    double number() { return std::strtod(token().c_str(), nullptr); }
    long long integer() { return std::stoll(token()); }
    bool flag() { return integer() != 0; }
    std::string text() { return std::string(bytes()); }
    // A text in place (M's bytes are not copied before they are).
    std::string_view bytes() {
        const std::size_t colon = in_.find(':', at_);
        LFRC_ASSERT(colon != std::string::npos, "a result's text has its length");
        const std::size_t length = std::stoul(std::string(in_.substr(at_, colon - at_)));
        LFRC_ASSERT(colon + 1 + length < in_.size(), "a result's text is complete");
        at_ = colon + 1 + length + 1;
        return in_.substr(colon + 1, length);
    }
    cas::Rational rational() { return cas::Rational(text().c_str()); }
    template <class S>
    BasicLfr<S> lfr() {
        const Index rows = integer(), cols = integer();
        std::vector<Block> blocks(static_cast<std::size_t>(integer()));
        Index n = 0;
        for (auto& b : blocks) {
            b.kind = static_cast<BlockKind>(integer());
            b.param = static_cast<int>(integer());
            b.copy = static_cast<int>(integer());
            b.size = integer();
            n += b.size;
        }
        MatrixOf<S> M(n + rows, n + cols);
        if constexpr (std::is_same_v<S, double>) {
            const std::string_view data = bytes();
            LFRC_ASSERT(data.size() == sizeof(double) * M.size(), "a result's M has its size");
            if (!data.empty()) std::memcpy(M.data(), data.data(), data.size());  // an empty M has no data()
        } else {
            for (Index k = 0; k < M.size(); ++k) M.data()[k] = rational();
        }
        return BasicLfr<S>(std::move(M), std::move(blocks), rows, cols);
    }
    Verification check() {
        Verification v;
        v.maxAbsoluteError = number();
        v.maxRelativeError = number();
        v.samples = static_cast<int>(integer());
        v.replaced = static_cast<int>(integer());
        v.tolerance = number();
        v.passed = flag();
        v.failure = text();
        return v;
    }
    // The model's symbol of that name (one symbol per name otherwise, as the writer had).
    GiNaC::symbol symbol(const std::string& name) {
        const auto [at, added] = known_.emplace(name, GiNaC::symbol(name));
        if (added) names_.reset();
        return at->second;
    }
    std::vector<GiNaC::symbol> symbols() {
        std::vector<GiNaC::symbol> list(static_cast<std::size_t>(integer()));
        for (auto& s : list) s = symbol(text());
        return list;
    }
    reduce::Form form() {
        reduce::Form f;
        f.kind = static_cast<reduce::Form::Kind>(integer());
        f.size = static_cast<unsigned>(integer());
        GiNaC::archive archived;
        std::istringstream entries(text());
        entries >> archived;
        if (!names_) {  // once per read: the symbols come before the forms
            names_.emplace();
            for (const auto& [name, s] : known_) names_->append(s);
        }
        f.entries = GiNaC::ex_to<GiNaC::matrix>(archived.unarchive_ex(*names_, "entries"));
        const Index rows = integer(), cols = integer();
        f.constant.resize(rows, cols);
        const std::string_view data = bytes();
        LFRC_ASSERT(data.size() == sizeof(double) * f.constant.size(), "a form's constant has its size");
        if (!data.empty()) std::memcpy(f.constant.data(), data.data(), data.size());  // nor an empty constant
        if (flag()) {
            const Index exactRows = integer(), exactCols = integer();
            cas::RationalMatrix exact(exactRows, exactCols);
            for (Index k = 0; k < exact.size(); ++k) exact.data()[k] = rational();
            f.exactConstant = std::move(exact);
        }
        f.parts.resize(static_cast<std::size_t>(integer()));
        for (auto& part : f.parts) part = form();
        return f;
    }

private:
    std::string token() {
        const std::size_t space = in_.find(' ', at_);
        LFRC_ASSERT(space != std::string::npos, "a result's number is complete");
        std::string t(in_.substr(at_, space - at_));
        at_ = space + 1;
        return t;
    }
    std::string_view in_;
    std::size_t at_ = 0;
    std::map<std::string, GiNaC::symbol> known_;
    std::optional<GiNaC::lst> names_;  // known_ as the archive's list of symbols
};

// Every symbol of a form's entries, so the reader knows them by name before the archive does.
void formSymbols(const reduce::Form& f, std::vector<GiNaC::symbol>& out) {
    for (unsigned i = 0; i < f.entries.rows(); ++i)
        for (unsigned j = 0; j < f.entries.cols(); ++j)
            for (GiNaC::const_preorder_iterator it = f.entries(i, j).preorder_begin();
                 it != f.entries(i, j).preorder_end(); ++it)
                if (GiNaC::is_a<GiNaC::symbol>(*it)) out.push_back(GiNaC::ex_to<GiNaC::symbol>(*it));
    for (const auto& part : f.parts) formSymbols(part, out);
}

}  // namespace

namespace {
void writeResult(Writer& w, const RealizeResult& r) {
    w.text(r.method);
    std::vector<GiNaC::symbol> symbols;
    if (r.form) formSymbols(*r.form, symbols);
    w.symbols(symbols);
    w.integer(r.form.has_value());
    if (r.form) w.form(*r.form);
    const auto& c = r.choices;
    w.text(c.split);
    w.integer(c.splitsSearched);
    w.integer(static_cast<long long>(c.splitsSkipped));
    w.integer(static_cast<long long>(c.orderings.size()));
    for (const auto& o : c.orderings) {
        w.integer(o.row), w.integer(o.col), w.integer(o.order);
        w.symbols(o.ordering);
    }
    w.symbols(c.parameterOrder);
    w.text(c.stopped);
    w.text(c.start);
    w.integer(c.startsSearched);
    w.integer(c.exhaustive.ran), w.integer(c.exhaustive.nodes), w.integer(c.exhaustive.cut);
    w.integer(c.exhaustive.complete);
    w.integer(c.reduceNodes);
    w.integer(r.search.has_value());
    if (r.search) {
        const auto& s = *r.search;
        w.integer(s.candidates), w.integer(s.evaluated), w.text(s.stopped), w.integer(s.beyondBudget);
        w.integer(s.ownResultKept), w.integer(s.skipped), w.text(s.what);
    }
    w.lfr(r.lfr);
    w.integer(r.exact.has_value());
    if (r.exact) w.lfr(*r.exact);
    w.integer(r.proof.has_value());
    if (r.proof) {
        const auto& p = *r.proof;
        w.integer(p.proved), w.integer(p.refuted), w.integer(p.points);
        w.integer(static_cast<long long>(p.gridSizes.size()));
        for (long size : p.gridSizes) w.integer(size);
        w.text(p.failure), w.integer(p.largestBits), w.number(p.seconds);
    }
    w.lfr(r.unminimized);
    w.integer(r.beforeSubstitution.has_value());
    if (r.beforeSubstitution) w.lfr(*r.beforeSubstitution);
    w.integer(static_cast<long long>(r.substitutions.size()));
    for (const auto& s : r.substitutions) w.integer(s.parameter), w.integer(s.occurrences), w.lfr(s.by);
    const auto& n = r.nodeReduction;
    w.integer(n.ran), w.integer(n.nodes), w.integer(n.reduced), w.integer(n.removed);
    w.integer(r.normalized);
    w.check(r.check);
    w.check(r.unminimizedCheck);
    for (const auto* note : {&r.minimizationNote, &r.approximationNote, &r.methodNote, &r.wellPosedness}) w.text(*note);
    w.number(r.seconds);
}

RealizeResult readResult(Reader& in) {
    RealizeResult r;
    r.method = in.text();
    in.symbols();  // known by name before the form's archive is read
    if (in.flag()) r.form = in.form();
    auto& c = r.choices;
    c.split = in.text();
    c.splitsSearched = in.integer();
    c.splitsSkipped = static_cast<unsigned long long>(in.integer());
    c.orderings.resize(static_cast<std::size_t>(in.integer()));
    for (auto& o : c.orderings) {
        o.row = static_cast<unsigned>(in.integer());
        o.col = static_cast<unsigned>(in.integer());
        o.order = in.integer();
        o.ordering = in.symbols();
    }
    c.parameterOrder = in.symbols();
    c.stopped = in.text();
    c.start = in.text();
    c.startsSearched = in.integer();
    c.exhaustive.ran = in.flag();
    c.exhaustive.nodes = in.integer();
    c.exhaustive.cut = in.integer();
    c.exhaustive.complete = in.flag();
    c.reduceNodes = in.flag();
    if (in.flag()) {
        SearchSummary s;
        s.candidates = in.integer();
        s.evaluated = in.integer();
        s.stopped = in.text();
        s.beyondBudget = in.integer();
        s.ownResultKept = in.flag();
        s.skipped = in.integer();
        s.what = in.text();
        r.search = s;
    }
    r.lfr = in.lfr<double>();
    if (in.flag()) r.exact = in.lfr<cas::Rational>();
    if (in.flag()) {
        Proof p;
        p.proved = in.flag();
        p.refuted = in.flag();
        p.points = in.integer();
        p.gridSizes.resize(static_cast<std::size_t>(in.integer()));
        for (long& size : p.gridSizes) size = in.integer();
        p.failure = in.text();
        p.largestBits = in.integer();
        p.seconds = in.number();
        r.proof = p;
    }
    r.unminimized = in.lfr<double>();
    if (in.flag()) r.beforeSubstitution = in.lfr<double>();
    r.substitutions.resize(static_cast<std::size_t>(in.integer()));
    for (auto& s : r.substitutions) {
        s.parameter = static_cast<int>(in.integer());
        s.occurrences = in.integer();
        s.by = in.lfr<double>();
    }
    auto& n = r.nodeReduction;
    n.ran = in.flag();
    n.nodes = in.integer();
    n.reduced = in.integer();
    n.removed = in.integer();
    r.normalized = in.flag();
    r.check = in.check();
    r.unminimizedCheck = in.check();
    for (auto* note : {&r.minimizationNote, &r.approximationNote, &r.methodNote, &r.wellPosedness}) *note = in.text();
    r.seconds = in.number();
    return r;
}
}  // namespace

std::string resultText(const RealizeResult& result) {
    Writer w;
    writeResult(w, result);
    return w.take();
}

RealizeResult resultOfText(std::string_view text, const cas::Model& model) {
    Reader in(text, model);
    return readResult(in);
}

std::string outcomeText(const std::string& failure, const std::optional<RealizeResult>& result) {
    Writer w;
    w.text(failure);
    w.integer(result.has_value());
    if (result) writeResult(w, *result);
    return w.take();
}

void readOutcome(std::string_view text, const cas::Model& model, std::string& failure,
                 std::optional<RealizeResult>& result) {
    Reader in(text, model);
    failure = in.text();
    if (in.flag()) result = readResult(in);
    else result.reset();
}

}  // namespace lfrc::realize
