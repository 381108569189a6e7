// What leaves lfrc: the block notation, the export formats (the MAT-file read back through libmatio),
// the pictures (rendered to PNG, read back through cairo), evaluation at complex s.
#include <cairo.h>
#include <matio.h>

#include <catch2/catch.hpp>
#include <set>

#include "lfrc/cas/error.hpp"
#include "lfrc/realize/check/reference.hpp"
#include "lfrc/realize/draw/draw.hpp"
#include "lfrc/realize/driver/pipeline.hpp"
#include "lfrc/realize/export/blocks.hpp"
#include "lfrc/realize/export/escape.hpp"
#include "lfrc/realize/export/export.hpp"
#include "tests/support.hpp"

using namespace lfrc;
using namespace lfrc::realize;

namespace {

RealizeResult realizeExample(const cas::Model& model, const std::string& method, bool normalizeAndReduce = true) {
    RealizeOptions o;
    o.method = method;
    o.normalize = normalizeAndReduce;
    o.minimize = normalizeAndReduce ? "nd" : "none";
    return realizeModel(model, o);
}

// Width, height and the number of distinct colours of a PNG, and the share of non-white pixels.
struct PngSummary {
    int width = 0, height = 0;
    std::size_t colours = 0;
    double inked = 0;
};
PngSummary summarizePng(const std::string& path) {
    cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
    PngSummary out;
    if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
        out.width = cairo_image_surface_get_width(s);
        out.height = cairo_image_surface_get_height(s);
        const int stride = cairo_image_surface_get_stride(s);
        const unsigned char* data = cairo_image_surface_get_data(s);
        std::set<std::uint32_t> colours;
        long inked = 0;
        for (int y = 0; y < out.height; ++y)
            for (int x = 0; x < out.width; ++x) {
                const std::uint32_t pixel = reinterpret_cast<const std::uint32_t*>(data + y * stride)[x] & 0xffffff;
                colours.insert(pixel);
                inked += pixel != 0xffffff;
            }
        out.colours = colours.size();
        out.inked = static_cast<double>(inked) / (static_cast<double>(out.width) * out.height);
    }
    cairo_surface_destroy(s);
    return out;
}

}  // namespace

TEST_CASE("blocks print one way: {name size, ...} in the model's order, special blocks after", "[export]") {
    const auto model = test::example("hecker_rcam_a29");
    CHECK(blocksText(model, std::vector<long>{2, 4, 2, 1}) == "{m 2, V 4, Xcg 2, Zcg 1}");
    CHECK(blocksText(model, std::vector<long>{2, 0, 2, 0}, true) == "{m 2, Xcg 2}");
    const auto none = realizeExample(model, "none", false);
    CHECK(blocksText(model, none.lfr) == "{m 12, V 30, Xcg 18, Zcg 9} + constant block 1 of size 18");
    CHECK(blockName(model, BlockLabel::integrator()) == "1/s");
}

TEST_CASE("export formats follow the extension or --format, anything else is refused", "[export]") {
    CHECK(exportFormat("a.m", "") == ExportFormat::Matlab);
    CHECK(exportFormat("dir.x/a.mat", "") == ExportFormat::Mat5);
    CHECK(exportFormat("a.json", "") == ExportFormat::Json);
    CHECK(exportFormat("a.out", "mat73") == ExportFormat::Mat73);
    CHECK_THROWS_AS(exportFormat("a.txt", ""), InputError);
    CHECK_THROWS_WITH(exportFormat("a.m", "xls"), Catch::Contains("not json, m, mat or mat73"));
}

TEST_CASE("the MATLAB function returns M, the blocks, Fu, blk and the check's points", "[export]") {
    const auto model = test::example("hecker_rcam_a29");
    const auto r = realizeExample(model, "vs_etd");
    const auto e = exportedLfr(model, r.lfr, true, "vs_etd", r.check.maxRelativeError, {});
    REQUIRE(e.samples.size() == 10);
    const std::string script = matlabFunction(e, "a29");
    CHECK(script.rfind("function result = a29()\n", 0) == 0);
    for (const char* expected : {"result.M = [", "result.blocks = struct('name', {'m', 'V', 'Xcg', 'Zcg'}",
                                 "'size', {2, 4, 2, 3}", "result.Fu = @(varargin) lfrc_fu(result, varargin{:});",
                                 "result.blk = [-2 0;\n    -4 0;\n    -2 0;\n    -3 0];", "result.check.G(:, :, 10) =",
                                 "exist('ureal')", "ureal('m', 125000, 'Range', [100000 150000])",
                                 "result.uss = lft(blkdiag(", "\nfunction t = lfrc_coordinates(lfr, p)"})
        CHECK_THAT(script, Catch::Contains(expected));
    // A descriptor model: Fu takes s, the check's s are complex, the integrator is an ss object.
    const auto roll = test::example("hecker_roll_descriptor");
    const auto d = realizeExample(roll, "etd");
    const std::string dynamic =
        matlabFunction(exportedLfr(roll, d.lfr, true, "etd", d.check.maxRelativeError, {}), "roll");
    for (const char* expected :
         {"result.dynamic = true;", "result.check.s = complex(", "ss(zeros(4), eye(4), eye(4), 0)"})
        CHECK_THAT(dynamic, Catch::Contains(expected));
    // The function is named as its file, which must be able to hold one.
    CHECK(matlabFunctionName("out/a29_lfr.m") == "a29_lfr");
    for (const char* bad : {"x-y.m", "2nd.m", "dir/.m", "a b.m"}) CHECK_THROWS_AS(matlabFunctionName(bad), InputError);
    CHECK_THROWS_WITH(exportFormat("my-model.m", ""), Catch::Contains("is not a function name"));
}

TEST_CASE("the MATLAB script of an exact LFR says it was proved (MATLAB has no rationals: M is its rounding)",
          "[export][exact]") {
    const auto model = test::example("hecker_rcam_a29");
    RealizeOptions o;
    o.method = "vs_etd";
    o.normalize = true;
    o.minimize = "nd";
    o.exact = true;
    const auto r = realizeModel(model, o);
    REQUIRE(r.proof);
    auto e = exportedLfr(model, r.lfr, true, "vs_etd", r.check.maxRelativeError, {});
    CHECK_THAT(matlabFunction(e, "a29"), !Catch::Contains("rational entries"));
    e.proof = r.proof;
    CHECK_THAT(matlabFunction(e, "a29"),
               Catch::Contains("rational entries (up to " + std::to_string(r.proof->largestBits) + " bits") &&
                   Catch::Contains("proved equal to the model") && Catch::Contains("1125 rational"));
    e.proof->proved = false;
    e.proof->failure = "its grid is beyond the proof's limit";
    CHECK_THAT(matlabFunction(e, "a29"), Catch::Contains("not proved: its grid is beyond the proof's limit"));
}

TEST_CASE("the MAT-file holds M, its parts, the blocks and the check's points, read back by libmatio", "[export]") {
    const auto roll = test::example("hecker_roll_descriptor");
    const auto r = realizeExample(roll, "etd");
    const auto e = exportedLfr(roll, r.lfr, true, "etd", r.check.maxRelativeError, {});
    // v5 (read by SciPy in the Python tests) and v7.3 (HDF5; Octave cannot read its struct arrays).
    for (const auto format : {ExportFormat::Mat5, ExportFormat::Mat73}) {
        INFO((format == ExportFormat::Mat5 ? "v5" : "v7.3"));
        const std::string path = "/tmp/lfrc-test-roll.mat";
        writeMatFile(path, e, format);
        mat_t* file = Mat_Open(path.c_str(), MAT_ACC_RDONLY);
        REQUIRE(file != nullptr);
        CHECK(Mat_GetVersion(file) == (format == ExportFormat::Mat5 ? MAT_FT_MAT5 : MAT_FT_MAT73));
        matvar_t* M = Mat_VarRead(file, "M");
        REQUIRE(M != nullptr);
        REQUIRE(M->rank == 2);
        CHECK(static_cast<Index>(M->dims[0]) == r.lfr.M().rows());
        const Eigen::Map<const Eigen::MatrixXd> read(static_cast<const double*>(M->data), r.lfr.M().rows(),
                                                     r.lfr.M().cols());
        CHECK(read == r.lfr.M());
        Mat_VarFree(M);
        matvar_t* blocks = Mat_VarRead(file, "blocks");
        REQUIRE(blocks != nullptr);
        CHECK(blocks->class_type == MAT_C_STRUCT);
        CHECK(blocks->dims[1] == r.lfr.blocks().size());
        matvar_t* first = Mat_VarGetStructFieldByName(blocks, "name", 0);
        REQUIRE(first != nullptr);
        std::string name;  // v7.3 reads characters back as 16-bit units
        for (std::size_t k = 0; k < first->dims[1]; ++k)
            name += static_cast<const char*>(first->data)[k * static_cast<std::size_t>(first->data_size)];
        CHECK(name == "1/s");
        Mat_VarFree(blocks);
        matvar_t* blk = Mat_VarRead(file, "blk");  // mussv's structure, a row [-r 0] per parameter block
        REQUIRE(blk != nullptr);
        const Eigen::MatrixXi expected = mussvBlocks(r.lfr.blocks());
        CHECK(static_cast<Index>(blk->dims[0]) == expected.rows());
        CHECK(static_cast<const double*>(blk->data)[0] == expected(0, 0));
        Mat_VarFree(blk);
        matvar_t* G = Mat_VarRead(file, "check_G");
        REQUIRE(G != nullptr);
        CHECK(G->rank == 3);
        CHECK(G->isComplex);
        CHECK(G->dims[2] == e.samples.size());
        const auto* split = static_cast<const mat_complex_split_t*>(G->data);
        CHECK(static_cast<const double*>(split->Re)[0] == e.samples[0].model(0, 0).real());
        CHECK(static_cast<const double*>(split->Im)[0] == e.samples[0].model(0, 0).imag());
        Mat_VarFree(G);
        Mat_Close(file);
    }
}

TEST_CASE("descriptor models are checked at real s and on the imaginary axis", "[export][verify]") {
    const auto roll = test::example("hecker_roll_descriptor");
    const auto set = samplePoints(roll, modelReference(roll), true, true, 20, 1);
    REQUIRE(set.points.size() == 20);
    int imaginary = 0, real = 0;
    for (const auto& p : set.points) {
        if (p.inverseS.real() == 0 && p.inverseS.imag() != 0) ++imaginary;
        if (p.inverseS.imag() == 0 && p.inverseS.real() > 0) ++real;
    }
    CHECK(imaginary == 10);
    CHECK(real == 10);
    const auto r = realizeExample(roll, "vs_etd");
    for (const auto& p : set.points) {
        const Eigen::MatrixXcd F = evaluateAtSample(r.lfr, p);
        CHECK((F - p.model).norm() <= 1e-9 * std::max(1.0, p.model.norm()));
    }
}

TEST_CASE("the form tree and the compare plot are drawn as non-trivial pictures", "[export][draw]") {
    const auto model = test::example("hecker_rcam_a29");
    const auto r = realizeExample(model, "vs_etd", false);
    REQUIRE(r.form);
    drawFormTree(*r.form, model, "vs_etd", "/tmp/lfrc-test-tree.png");
    const auto tree = summarizePng("/tmp/lfrc-test-tree.png");
    CHECK(tree.width > 500);
    CHECK(tree.height > 200);
    CHECK(tree.colours >= 3);  // the two node colours and black at least
    CHECK(tree.inked > 0.05);
    CHECK_THROWS_AS(drawFormTree(*r.form, model, "vs_etd", "/tmp/lfrc-test-tree.bmp"), InputError);

    Comparison c;
    for (const char* method : {"none", "etd", "vs_etd"}) {
        ComparisonRow row;
        row.method = method;
        row.result = realizeExample(model, method);
        c.rows.push_back(row);
    }
    c.best = 2;
    c.bound = OrderBound{};
    c.bound->lowerBound = 9;
    plotComparison(c, model, "/tmp/lfrc-test-plot.png");
    const auto plot = summarizePng("/tmp/lfrc-test-plot.png");
    CHECK(plot.width >= 700);
    CHECK(plot.colours >= 9);  // four parameters in two shades, the bound's red, black
    CHECK(plot.inked > 0.05);
    CHECK_THROWS_AS(plotComparison(c, model, "/tmp/lfrc-test-plot"), InputError);
}

TEST_CASE("a user's string never becomes code or markup: one escape per format", "[export][escape]") {
    const std::string hostile = "demo'\"\ndisp(\"INJECTED\")\n% ; < & > \\N \x01 end";
    // MATLAB: quotes doubled, control characters as char(N) outside the quotes.
    CHECK(matlabString("it's") == "'it''s'");
    CHECK(matlabString("a\nb") == "['a' char(10) 'b']");
    CHECK(matlabString(hostile).find('\n') == std::string::npos);
    // Comments and the terminal: no control character left, the text still readable.
    CHECK(printable(hostile) == "demo'\"\\ndisp(\"INJECTED\")\\n% ; < & > \\N \\x01 end");
    // Graphviz: its escapes (\N, \G, \l) are not read in the user's text, and no control characters.
    CHECK(graphvizLabel("a\\Nb\nc") == "a\\\\Nb\\\\nc");
    // cairo: UTF-8 kept, invalid bytes shown as '?'.
    CHECK(drawableText("\xce\xb1 \xff") == "\xce\xb1 ?");
    // The script of a model with that name: the name only in the first comment line, escaped.
    const cas::Model model = cas::readModelText(
        R"({"name": "demo'\"\ndisp(\"INJECTED\")\n%", "parameters": [{"name": "x", "min": 1, "max": 2}],
            "matrix": [["x + 1"]]})",
        "hostile");
    const RealizeResult r = realizeExample(model, "horner", false);
    const std::string script = matlabFunction(exportedLfr(model, r.lfr, false, "horner", 0, {}), "hostile");
    const std::string comment = script.substr(script.find('\n') + 1);
    CHECK(comment.substr(0, comment.find('\n')) ==
          "% LFR of the model 'demo'\"\\ndisp(\"INJECTED\")\\n%' written by lfrc (method horner).");
    CHECK(script.find("\ndisp(") == std::string::npos);
}
