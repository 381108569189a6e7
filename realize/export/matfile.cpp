// The MAT-file of an exported LFR, through libmatio: the variables of the .m script as arrays, the
// block list as a struct array (name, size, parameter, min, max, nominal, gamma, alpha, beta).
#include <matio.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/workers.hpp"
#include "lfrc/realize/export/export.hpp"
#include "lfrc/realize/export/output_file.hpp"

namespace lfrc::realize {

namespace {

struct VariableDeleter {
    void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using Variable = std::unique_ptr<matvar_t, VariableDeleter>;

// matio copies nothing with MAT_F_DONT_COPY_DATA unset: Mat_VarCreate copies the data.
Variable realArray(const char* name, const std::vector<std::size_t>& dims, const double* data) {
    auto d = dims;
    return Variable(Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, static_cast<int>(d.size()), d.data(),
                                  const_cast<double*>(data), 0));
}

Variable complexArray(const char* name, const std::vector<std::size_t>& dims, const std::vector<double>& re,
                      const std::vector<double>& im) {
    auto d = dims;
    mat_complex_split_t split{const_cast<double*>(re.data()), const_cast<double*>(im.data())};
    return Variable(
        Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, static_cast<int>(d.size()), d.data(), &split, MAT_F_COMPLEX));
}

Variable matrix(const char* name, const Eigen::MatrixXd& m) {
    return realArray(name, {static_cast<std::size_t>(m.rows()), static_cast<std::size_t>(m.cols())}, m.data());
}

Variable scalar(const char* name, double x) { return realArray(name, {1, 1}, &x); }

Variable text(const char* name, const std::string& s) {
    std::size_t dims[2] = {1, s.size()};
    return Variable(Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UTF8, 2, dims, const_cast<char*>(s.data()), 0));
}

// A struct array of `count` elements; field values set by `set(field, index)`.
Variable structArray(const char* name, const std::vector<const char*>& fields, std::size_t count,
                     const std::function<Variable(const std::string& field, std::size_t index)>& value) {
    std::size_t dims[2] = {1, count};
    auto names = fields;
    Variable s(Mat_VarCreateStruct(name, 2, dims, names.data(), static_cast<unsigned>(names.size())));
    if (!s) return s;
    for (std::size_t i = 0; i < count; ++i)
        for (const char* f : fields) Mat_VarSetStructFieldByName(s.get(), f, i, value(f, i).release());
    return s;
}

// M and its parts [A B; C D].
std::vector<Variable> partitionVariables(const Lfr& lfr) {
    std::vector<Variable> variables;
    variables.push_back(matrix("M", lfr.M()));
    variables.push_back(matrix("A", lfr.A()));
    variables.push_back(matrix("B", lfr.B()));
    variables.push_back(matrix("C", lfr.C()));
    variables.push_back(matrix("D", lfr.D()));
    return variables;
}

// blocks: name, kind, size, parameter (its index, 0 for the fixed blocks), a parameter block's range
// and map (NaN for the fixed blocks); the same for the LFRs of models and of systems.
Variable rangeField(const ExportedParameter& p, const std::string& f) {
    if (f == "nominal" && p.nominalImag != 0) return complexArray(nullptr, {1, 1}, {p.nominal}, {p.nominalImag});
    return scalar(nullptr, f == "min"       ? p.min
                           : f == "max"     ? p.max
                           : f == "nominal" ? p.nominal
                           : f == "gamma"   ? p.map.gamma
                           : f == "alpha"   ? p.map.alpha
                                            : p.map.beta);
}
Variable blocksVariable(const std::vector<Block>& blocks, const std::vector<std::string>& names,
                        const std::vector<ExportedParameter>& parameters) {
    return structArray("blocks",
                       {"name", "kind", "size", "parameter", "min", "max", "nominal", "gamma", "alpha", "beta"},
                       blocks.size(), [&](const std::string& f, std::size_t i) {
                           const Block& b = blocks[i];
                           if (f == "name") return text(nullptr, names.at(i));
                           if (f == "kind") return text(nullptr, kindInfo(b.kind).word);
                           if (f == "size") return scalar(nullptr, static_cast<double>(b.size));
                           if (f == "parameter") return scalar(nullptr, b.ofParameter() ? b.param + 1 : 0);
                           return b.ofParameter() ? rangeField(parameters.at(b.param), f) : scalar(nullptr, NAN);
                       });
}

// The variables of the file, in the order of the .m script.
std::vector<Variable> matVariables(const ExportedLfr& e) {
    const Lfr& lfr = e.lfr;
    const bool dynamic = lfr.integratorSize() > 0;
    std::vector<Variable> variables = partitionVariables(lfr);
    variables.push_back(scalar("normalized", e.normalized ? 1 : 0));
    variables.push_back(text("model", e.model));
    variables.push_back(text("method", e.method));
    variables.push_back(text("convention", "G = D + C*Delta*(I - A*Delta)^-1*B, M = [A B; C D]"));
    const auto& blocks = lfr.blocks();
    variables.push_back(matrix("blk", mussvBlocks(blocks).cast<double>()));
    variables.push_back(blocksVariable(blocks, e.blockNames, e.parameters));
    variables.push_back(structArray("parameters", {"name", "min", "max", "nominal", "gamma", "alpha", "beta"},
                                    e.parameters.size(), [&](const std::string& f, std::size_t i) {
                                        if (f == "name") return text(nullptr, e.parameters[i].name);
                                        return rangeField(e.parameters[i], f);
                                    }));
    // The check's points: values (points x parameters), s (points x 1, complex), G (rows x cols x points).
    const std::size_t count = e.samples.size(), k = e.parameters.size();
    const auto rows = static_cast<std::size_t>(lfr.rows()), cols = static_cast<std::size_t>(lfr.cols());
    std::vector<double> values(count * k), sRe(count), sIm(count), gRe, gIm;
    for (std::size_t q = 0; q < count; ++q) {
        const auto& point = e.samples[q];
        for (std::size_t i = 0; i < k; ++i) values[i * count + q] = static_cast<double>(point.values[i]);
        const std::complex<double> s = point.inverseS == 0.0 ? 0.0 : 1.0 / point.inverseS;
        sRe[q] = s.real();
        sIm[q] = s.imag();
        for (std::size_t j = 0; j < cols; ++j)
            for (std::size_t i = 0; i < rows; ++i) {
                gRe.push_back(point.model(i, j).real());
                gIm.push_back(point.model(i, j).imag());
            }
    }
    variables.push_back(realArray("check_values", {count, k}, values.data()));
    if (dynamic) variables.push_back(complexArray("check_s", {count, 1}, sRe, sIm));
    variables.push_back(dynamic ? complexArray("check_G", {rows, cols, count}, gRe, gIm)
                                : realArray("check_G", {rows, cols, count}, gRe.data()));
    variables.push_back(scalar("check_max_relative_error", e.maxRelativeError));
    return variables;
}

// What a library prints on stderr while it works (HDF5's error stack runs to a hundred lines),
// kept to be one line of lfrc's message instead.
class CapturedStderr {
public:
    CapturedStderr() : file_(std::tmpfile()) {
        std::fflush(stderr);
        saved_ = dup(2);
        if (file_ && saved_ >= 0) dup2(fileno(file_), 2);
    }
    ~CapturedStderr() {
        restore();
        if (file_) std::fclose(file_);
    }
    CapturedStderr(const CapturedStderr&) = delete;
    CapturedStderr& operator=(const CapturedStderr&) = delete;
    // The first line printed, if any (the rest is the library's stack).
    std::string firstLine() {
        if (!file_) return "";
        std::fflush(stderr);
        std::rewind(file_);
        char line[512] = "";
        if (!std::fgets(line, sizeof line, file_)) return "";
        std::string text(line);
        while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
        return text;
    }

private:
    void restore() {
        if (saved_ < 0) return;
        std::fflush(stderr);
        dup2(saved_, 2);
        close(saved_);
        saved_ = -1;
    }
    std::FILE* file_;
    int saved_ = -1;
};

// Reads the file back as a user's reader would: every variable there, M of the size written.
void checkMatFile(const std::string& file, const std::string& path, const Eigen::MatrixXd& M, std::size_t count) {
    std::unique_ptr<mat_t, int (*)(mat_t*)> mat(Mat_Open(file.c_str(), MAT_ACC_RDONLY), Mat_Close);
    auto bad = [&](const std::string& why) { return InputError("cannot write the MAT-file '" + path + "': " + why); };
    if (!mat) throw bad("the file written cannot be read back");
    std::size_t found = 0;
    for (matvar_t* v; (v = Mat_VarReadNextInfo(mat.get())) != nullptr; ++found) {
        const Variable info(v);
        if (std::string(info->name) == "M" && (info->rank != 2 || info->dims[0] != static_cast<std::size_t>(M.rows()) ||
                                               info->dims[1] != static_cast<std::size_t>(M.cols())))
            throw bad("M read back is not of the size written");
    }
    if (found != count)
        throw bad("read back " + std::to_string(found) + " of the " + std::to_string(count) + " variables written");
}

// The variables of an uncertain system's file.
std::vector<Variable> systemMatVariables(const std::string& name, const System& system,
                                         const InterconnectionCheck& check) {
    const Lfr& lfr = system.lfr;
    std::vector<Variable> variables = partitionVariables(lfr);
    variables.push_back(text("name", name));
    variables.push_back(text("convention", "G = D + C*Delta*(I - A*Delta)^-1*B, M = [A B; C D]"));
    variables.push_back(matrix("blk", mussvBlocks(lfr.blocks()).cast<double>()));
    const auto& blocks = lfr.blocks();
    std::vector<ExportedParameter> exported;
    for (const auto& p : system.parameters) exported.push_back(exportedParameter(p));
    std::vector<std::string> names;
    for (const auto& b : blocks)
        names.push_back(b.ofParameter() ? system.parameters.at(b.param).name : kindInfo(b.kind).name);
    variables.push_back(blocksVariable(blocks, names, exported));
    const auto& parameters = system.parameters;
    variables.push_back(structArray("parameters",
                                    {"name", "kind", "size", "min", "max", "nominal", "gamma", "alpha", "beta"},
                                    parameters.size(), [&](const std::string& f, std::size_t i) {
                                        if (f == "name") return text(nullptr, parameters[i].name);
                                        if (f == "kind") return text(nullptr, kindInfo(parameters[i].kind).word);
                                        if (f == "size")
                                            return scalar(nullptr, static_cast<double>(parameters[i].size));
                                        return rangeField(exported[i], f);
                                    }));
    // The check's points, complex: values (points x parameters), each full block's matrices, s, G.
    const std::size_t count = check.points.size(), k = parameters.size();
    const auto rows = static_cast<std::size_t>(lfr.rows()), cols = static_cast<std::size_t>(lfr.cols());
    std::vector<double> vRe(count * k, NAN), vIm(count * k, NAN), sRe(count, NAN), sIm(count, NAN), gRe, gIm;
    for (std::size_t q = 0; q < count; ++q) {
        const auto& point = check.points[q];
        for (std::size_t i = 0; i < k; ++i)
            if (auto at = point.values.find(parameters[i].name); at != point.values.end()) {
                vRe[i * count + q] = at->second.real();
                vIm[i * count + q] = at->second.imag();
            }
        if (point.s) {
            sRe[q] = point.s->real();
            sIm[q] = point.s->imag();
        }
        for (std::size_t j = 0; j < cols; ++j)
            for (std::size_t i = 0; i < rows; ++i) {
                gRe.push_back(point.expected(i, j).real());
                gIm.push_back(point.expected(i, j).imag());
            }
    }
    std::vector<std::size_t> full;
    for (std::size_t i = 0; i < k; ++i)
        if (parameters[i].kind == BlockKind::Full) full.push_back(i);
    variables.push_back(
        structArray("check_full", {"name", "value"}, full.size(), [&](const std::string& f, std::size_t i) {
            const UncertainParameter& p = parameters[full[i]];
            if (f == "name") return text(nullptr, p.name);
            const auto n = static_cast<std::size_t>(p.size);
            std::vector<double> re, im;
            for (const auto& point : check.points)
                for (std::size_t c = 0; c < n; ++c)
                    for (std::size_t r = 0; r < n; ++r) {
                        re.push_back(point.full.at(p.name)(r, c).real());
                        im.push_back(point.full.at(p.name)(r, c).imag());
                    }
            return complexArray(nullptr, {n, n, count}, re, im);
        }));
    variables.push_back(complexArray("check_values", {count, k}, vRe, vIm));
    variables.push_back(complexArray("check_s", {count, 1}, sRe, sIm));
    variables.push_back(complexArray("check_G", {rows, cols, count}, gRe, gIm));
    variables.push_back(scalar("check_max_relative_error", check.maxRelativeError));
    return variables;
}

// The variables written atomically in the format, read back and checked (M of its size).
void writeVariables(const std::string& path, const std::vector<Variable>& variables, const Eigen::MatrixXd& M,
                    ExportFormat format) {
    LFRC_ASSERT(format == ExportFormat::Mat5 || format == ExportFormat::Mat73, "a MAT-file format");
    const mat_ft version = format == ExportFormat::Mat73 ? MAT_FT_MAT73 : MAT_FT_MAT5;
    auto write = [&](const std::string& file) {
        CapturedStderr library;
        auto fail = [&](const std::string& what) {
            const std::string said = library.firstLine();
            return InputError("cannot write the MAT-file '" + path + "': " + what +
                              (said.empty() ? "" : " (libmatio: " + said + ")"));
        };
        mat_t* created = Mat_CreateVer(file.c_str(), nullptr, version);
        if (!created)
            throw fail(format == ExportFormat::Mat73 ? "it cannot be created (v7.3 needs libmatio with HDF5)"
                                                     : "it cannot be created");
        std::unique_ptr<mat_t, int (*)(mat_t*)> mat(created, Mat_Close);
        for (const auto& v : variables) {
            LFRC_ASSERT(v != nullptr, "libmatio created every variable");
            if (Mat_VarWrite(mat.get(), v.get(), MAT_COMPRESSION_NONE) != 0)
                throw fail("the variable '" + std::string(v->name) + "' could not be written");
        }
        if (Mat_Close(mat.release()) != 0) throw fail("it could not be closed (the disk may be full)");
    };
    auto writeChecked = [&] {
        writeThroughTemporary(path, write,
                              [&](const std::string& file) { checkMatFile(file, path, M, variables.size()); });
    };
    if (format == ExportFormat::Mat5) return writeChecked();
    // HDF5 prints a stack on its errors and again when it closes with a file left open (at exit):
    // v7.3 is written in a process of its own, whose stderr is captured and whose exit runs nothing.
    std::optional<std::string> outcome;
    cas::runForked(
        1, 1,
        [&](long) {
            try {
                writeChecked();
            } catch (const Error& error) {
                return std::string(error.what());
            }
            return std::string();
        },
        [&](long, std::optional<std::string> text) { outcome = std::move(text); });
    if (!outcome) throw InputError("cannot write the MAT-file '" + path + "': its writer process died");
    if (!outcome->empty()) throw InputError(*outcome);
}

}  // namespace

void writeMatFile(const std::string& path, const ExportedLfr& e, ExportFormat format) {
    writeVariables(path, matVariables(e), e.lfr.M(), format);
}

void writeSystemMatFile(const std::string& path, const std::string& name, const System& system,
                        const InterconnectionCheck& check, ExportFormat format) {
    writeVariables(path, systemMatVariables(name, system, check), system.lfr.M(), format);
}

}  // namespace lfrc::realize
