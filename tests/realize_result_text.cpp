// A result as text and back (realize/driver/result_text.hpp): nothing dropped, the form's symbols
// the model's again, and compare's best row carrying its form.
#include <catch2/catch.hpp>

#include "tests/support.hpp"

#include "lfrc/realize/driver/compare.hpp"
#include "lfrc/realize/driver/result_text.hpp"
#include "lfrc/reduce/form.hpp"

using namespace lfrc;
using namespace lfrc::realize;

namespace {

void checkSame(const RealizeResult& a, const RealizeResult& b, const cas::Model& model) {
    CHECK(a.method == b.method);
    CHECK(a.lfr.M() == b.lfr.M());
    CHECK(a.lfr.blocks() == b.lfr.blocks());
    CHECK(a.unminimized.M() == b.unminimized.M());
    REQUIRE(a.form.has_value() == b.form.has_value());
    if (a.form) {
        CHECK(reduce::describe(*a.form) == reduce::describe(*b.form));
        const GiNaC::matrix difference = reduce::formMatrix(*a.form).sub(reduce::formMatrix(*b.form));
        for (unsigned i = 0; i < difference.rows(); ++i)
            for (unsigned j = 0; j < difference.cols(); ++j) CHECK(difference(i, j).expand().is_zero());
        // The symbols are the model's: the written order per parameter is the same.
        CHECK(reduce::writtenOrder(*a.form, model.symbols()) == reduce::writtenOrder(*b.form, model.symbols()));
        CHECK(reduce::isExact(*a.form) == reduce::isExact(*b.form));
    }
    REQUIRE(a.exact.has_value() == b.exact.has_value());
    if (a.exact) CHECK(a.exact->M() == b.exact->M());
    REQUIRE(a.proof.has_value() == b.proof.has_value());
    if (a.proof) {
        CHECK(a.proof->proved == b.proof->proved);
        CHECK(a.proof->points == b.proof->points);
        CHECK(a.proof->gridSizes == b.proof->gridSizes);
        CHECK(a.proof->largestBits == b.proof->largestBits);
    }
    REQUIRE(a.substitutions.size() == b.substitutions.size());
    for (std::size_t k = 0; k < a.substitutions.size(); ++k) {
        CHECK(a.substitutions[k].parameter == b.substitutions[k].parameter);
        CHECK(a.substitutions[k].occurrences == b.substitutions[k].occurrences);
        CHECK(a.substitutions[k].by.M() == b.substitutions[k].by.M());
    }
    CHECK(a.beforeSubstitution.has_value() == b.beforeSubstitution.has_value());
    CHECK(a.nodeReduction.ran == b.nodeReduction.ran);
    CHECK(a.nodeReduction.removed == b.nodeReduction.removed);
    CHECK(a.check.maxRelativeError == b.check.maxRelativeError);
    CHECK(a.check.passed == b.check.passed);
    CHECK(a.approximationNote == b.approximationNote);
    CHECK(a.minimizationNote == b.minimizationNote);
    CHECK(a.wellPosedness == b.wellPosedness);
    CHECK(a.choices.split == b.choices.split);
    CHECK(a.choices.orderings.size() == b.choices.orderings.size());
    CHECK(a.search.has_value() == b.search.has_value());
    CHECK(a.seconds == b.seconds);
    CHECK(a.normalized == b.normalized);
}

}  // namespace

TEST_CASE("a result goes to text and back whole", "[realize][result_text]") {
    struct Case {
        const char* model;
        const char* method;
        bool exact, tryHard, reduceNodes;
        const char* minimize;
    };
    for (const Case& c : {Case{"hecker_rcam_a29", "vs_etd", true, false, false, "nd"},
                          Case{"hecker_rcam_a29", "horner", false, true, false, "nd"},
                          Case{"marcos_aoa", "none", false, false, false, "none"},
                          Case{"belcastro_missile", "etd", false, false, true, "approx:0.01"},
                          Case{"hecker_roll_descriptor", "nasa", false, true, false, "nd"}}) {
        INFO(c.model << " " << c.method);
        const cas::Model model = test::example(c.model);
        RealizeOptions o;
        o.method = c.method;
        o.normalize = true;
        o.exact = c.exact;
        o.tryHard = c.tryHard;
        o.reduceNodes = c.reduceNodes;
        o.minimize = c.minimize;
        o.search.progress = false;
        o.search.workers = 1;
        const RealizeResult result = realizeModel(model, o);
        const RealizeResult again = resultOfText(resultText(result), model);
        checkSame(result, again, model);
        CHECK(resultText(again) == resultText(result));
        // A worker's outcome: the failure beside the result, or alone.
        std::string failure;
        std::optional<RealizeResult> read;
        readOutcome(outcomeText("its own starts failed: x", result), model, failure, read);
        CHECK(failure == "its own starts failed: x");
        REQUIRE(read);
        CHECK(resultText(*read) == resultText(result));
        readOutcome(outcomeText("", std::nullopt), model, failure, read);
        CHECK(failure.empty());
        CHECK_FALSE(read);
    }
}

TEST_CASE("compare's best row comes back from its worker with its form", "[realize][result_text]") {
    RealizeOptions o = compareDefaults();
    o.compare.quick = true;
    o.search.progress = false;
    const cas::Model model = test::example("hecker_rcam_a29");
    const Comparison table = compareMethods(model, o);
    REQUIRE(table.best >= 0);
    const auto& best = table.rows[table.best];
    REQUIRE(best.result->form);
    // The form's symbols are the model's (the written order counts them), and it is the row's form.
    CHECK(reduce::totalWrittenOrder(*best.result->form, model.symbols()) == best.result->unminimized.order());
}
