// tinygltf_check FILE...: every accessor of each glTF file (.gltf or .glb) read by tinygltf
// and by shrt, and their values compared exactly (tools/accessor_agreement.hpp). The CLI
// tests run it on every glTF file shrt writes, so that an output another loader reads
// differently fails them. Prints "FILE: N accessors agree" for each file that passes, one
// line per disagreement or load failure on standard error; exit 0, 1 on any problem, 2
// without a file.
#include <iostream>

#include "tools/accessor_agreement.hpp"

int main(int argc, char** argv) {
    if (argc < 2) {
        std::cerr << "usage: tinygltf_check FILE...\n";
        return 2;
    }
    int status = 0;
    for (int i = 1; i < argc; ++i) {
        const std::string file = argv[i];
        const shrt::tinygltf_check::FileAgreement result = shrt::tinygltf_check::check_file(file);
        for (const std::string& problem : result.problems) std::cerr << "tinygltf_check: " << problem << '\n';
        if (result.problems.empty())
            std::cout << file << ": " << result.agreed << " accessors agree\n";
        else
            status = 1;
    }
    return status;
}
