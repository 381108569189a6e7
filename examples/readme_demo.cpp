// The README's first example: a model written as strings, realized exactly, normalized, minimized
// and verified. Built by CMake, run by the test suite, and built by CI as an outside project
// against the installed package (examples/consumer).
#include <iostream>

#include <lfrc/lfrc.hpp>

int main() {
    lfrc::cas::Model model("demo");
    model.addParameter("m", 100000, 150000);  // nominal: the centre
    model.addParameter("beta", 1, 2);         // the model divides by beta: keep it away from 0
    model.addConstant("g", "9.81");           // exact: 981/100
    model.setMatrix({{"g*m/beta + m", "0"}, {"1", "m^2"}});

    lfrc::realize::RealizeOptions options;
    options.method = "etd";
    options.normalize = true;  // [Hecker, Lemma 2.8]: parameters in [-1, 1], no constant block
    options.minimize = "nd";   // exact n-D minimization
    const lfrc::realize::RealizeResult result = lfrc::realize::realizeModel(model, options);

    std::cout << "order " << result.lfr.order() << " {m " << result.lfr.parameterSize(0) << ", beta "
              << result.lfr.parameterSize(1) << "}, M is " << result.lfr.M().rows() << " x " << result.lfr.M().cols()
              << ", max relative error " << result.check.maxRelativeError << " over " << result.check.samples
              << " points\n";
    return result.check.maxRelativeError < 1e-9 ? 0 : 1;
}
