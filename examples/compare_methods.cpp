// A model built from strings in a loop (a tridiagonal family in two parameters), realized with two
// methods; the orders and verified errors side by side.
#include <iostream>
#include <string>
#include <vector>

#include "lfrc/cas/model.hpp"
#include "lfrc/realize/driver/pipeline.hpp"

int main() {
    const int size = 4;
    lfrc::cas::Model model("tridiagonal");
    model.addParameter("a", 1, 3);
    model.addParameter("b", -1, 1);
    std::vector<std::vector<std::string>> entries(size, std::vector<std::string>(size, "0"));
    for (int i = 0; i < size; ++i) {
        const std::string k = std::to_string(i + 1);
        entries[i][i] = k + "*a^2 + a*b + " + k;
        if (i + 1 < size) entries[i][i + 1] = entries[i + 1][i] = "b*(a + " + k + ")";
    }
    model.setMatrix(entries);

    bool verified = true;
    for (const char* method : {"none", "vs_etd"}) {
        lfrc::realize::RealizeOptions options;
        options.method = method;
        options.normalize = true;
        options.minimize = "nd";
        const auto result = lfrc::realize::realizeModel(model, options);
        std::cout << method << ": order " << result.unminimized.order() << ", minimized " << result.lfr.order()
                  << " {a " << result.lfr.parameterSize(0) << ", b " << result.lfr.parameterSize(1)
                  << "}, max relative error " << result.check.maxRelativeError << "\n";
        verified = verified && result.check.maxRelativeError < 1e-9;
    }
    return verified ? 0 : 1;
}
