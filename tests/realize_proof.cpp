// --exact: the LFR in rationals and its proof (realize/check/proof), on the benchmark models.
#include <catch2/catch.hpp>

#include "tests/support.hpp"

#include "lfrc/cas/error.hpp"
#include "lfrc/realize/check/proof.hpp"
#include "lfrc/realize/driver/pipeline.hpp"
#include "lfrc/realize/lfr/descriptor.hpp"
#include "lfrc/realize/lfr/minimize.hpp"
#include "lfrc/realize/lfr/normalize.hpp"

using namespace lfrc;
using namespace lfrc::realize;

namespace {
RealizeResult exactly(const std::string& example, const std::string& method, bool normalize,
                      const std::string& minimize) {
    RealizeOptions options;
    options.method = method;
    options.exact = true;
    options.normalize = normalize;
    options.minimize = minimize;
    return realizeModel(cas::readModelFile(test::examplePath(example)), options);
}
}  // namespace

TEST_CASE("a29 by vs_etd, exactly: order 11 in rationals, proved on a grid of 1125 points", "[realize][exact]") {
    for (bool normalize : {false, true}) {
        INFO("normalized " << normalize);
        const RealizeResult r = exactly("hecker_rcam_a29", "vs_etd", normalize, "nd");
        REQUIRE(r.exact);
        REQUIRE(r.proof);
        CHECK(r.lfr.order() == 11);
        CHECK(r.exact->order() == 11);
        CHECK(r.proof->proved);
        CHECK(r.proof->points == 1125);  // (r_i + the model's degree + 1) per parameter: 5 x 9 x 5 x 5
        CHECK(r.check.passed);
        // The printed double LFR is the rounding of the exact one.
        CHECK(r.lfr.M() == cas::toDouble(r.exact->M()));
        CHECK(r.exact->constantSize() == (normalize ? 0 : 3));
    }
}

TEST_CASE("generic by vs_etd, exactly: 42 proved; the exact n-D reduction decides ranks without a tolerance",
          "[realize][exact]") {
    const RealizeResult r = exactly("belcastro_generic", "vs_etd", true, "nd");
    CHECK(r.exact->order() == 42);
    CHECK(r.proof->proved);
    CHECK(r.proof->points == 4752);
    // horner's realization of order 446 reduces exactly to 63 (the double n-D reduction keeps more).
    ExactLfr horner = *exactly("belcastro_generic", "horner", false, "none").exact;
    CHECK(horner.order() == 446);
    CHECK(minimizeNd(horner).order() == 63);
}

TEST_CASE("the proof refutes a wrong LFR and says when its grid is too large", "[realize][exact]") {
    const cas::Model model = cas::readModelFile(test::examplePath("hecker_rcam_a29"));
    const RealizeResult r = exactly("hecker_rcam_a29", "vs_etd", false, "none");
    const GiNaC::matrix m = model.matrix();
    CHECK(proveEqual(*r.exact, m, model.symbols()).proved);
    // One entry of C off by 10^-30: no sample in double precision could see it; the proof does.
    cas::RationalMatrix M = r.exact->M();
    M(M.rows() - 1, 0) += cas::Rational(1) / cln::expt(cas::Rational(10), 30);
    const ExactLfr wrong(M, r.exact->blocks(), r.exact->rows(), r.exact->cols());
    const Proof refuted = proveEqual(wrong, m, model.symbols());
    CHECK(refuted.refuted);
    CHECK_FALSE(refuted.proved);
    // A grid beyond the work limit is not tried: not proved, not refuted.
    const Proof tooLarge = proveEqual(*r.exact, m, model.symbols(), 1000);
    CHECK_FALSE(tooLarge.proved);
    CHECK_FALSE(tooLarge.refuted);
    CHECK_THAT(tooLarge.failure, Catch::Contains("beyond the proof's limit"));
}

TEST_CASE("exactly: what cannot be done in rationals is refused by name", "[realize][exact]") {
    CHECK_THROWS_WITH(exactly("belcastro_generic", "nasa", false, "none"),
                      Catch::Contains("nasa is a numerical method"));
    CHECK_THROWS_WITH(exactly("belcastro_generic", "vs_etd", false, "1d"),
                      Catch::Contains("exact takes minimize none or nd"));
}

TEST_CASE("descriptor systems exactly: proved in 1/s and the parameters, a wrong entry refuted", "[realize][exact]") {
    for (const std::string example : {"hecker_roll_descriptor", "hecker_single_track_descriptor"}) {
        for (bool normalize : {false, true}) {
            INFO(example << " normalized " << normalize);
            const RealizeResult r = exactly(example, "vs_etd", normalize, "nd");
            REQUIRE(r.exact);
            CHECK(r.exact->integratorSize() > 0);
            CHECK(r.proof->proved);
            CHECK(r.check.passed);
            CHECK(r.lfr.M() == cas::toDouble(r.exact->M()));
            // The double path's order, or lower.
            RealizeOptions plain;
            plain.method = "vs_etd";
            plain.normalize = normalize;
            plain.minimize = "nd";
            CHECK(r.lfr.order() <= realizeModel(cas::readModelFile(test::examplePath(example)), plain).lfr.order());
        }
    }
    const cas::Model roll = cas::readModelFile(test::examplePath("hecker_roll_descriptor"));
    const ExactLfr lfr = *exactly("hecker_roll_descriptor", "vs_etd", false, "nd").exact;
    cas::RationalMatrix M = lfr.M();
    M(0, 0) += cas::Rational(1) / cln::expt(cas::Rational(10), 30);  // in the integrator's rows
    const GiNaC::symbol inverseS("w");
    std::vector<GiNaC::symbol> variables = roll.symbols();
    variables.push_back(inverseS);
    const GiNaC::matrix G = transferMatrix(*roll.system(), inverseS);
    CHECK(proveEqual(lfr, G, variables).proved);
    CHECK(proveEqual(ExactLfr(M, lfr.blocks(), lfr.rows(), lfr.cols()), G, variables).refuted);
}

TEST_CASE("Lemma 2.8 in rationals: the exact normalization is the double one, rounded", "[realize][exact]") {
    const RealizeResult exact = exactly("hecker_ex3_5", "horner", true, "none");
    RealizeOptions options;
    options.method = "horner";
    options.normalize = true;
    const RealizeResult plain = realizeModel(cas::readModelFile(test::examplePath("hecker_ex3_5")), options);
    REQUIRE(exact.lfr.M().rows() == plain.lfr.M().rows());
    CHECK((exact.lfr.M() - plain.lfr.M()).norm() <= 1e-12 * std::max(1.0, plain.lfr.M().norm()));
    CHECK(exact.proof->proved);
}
