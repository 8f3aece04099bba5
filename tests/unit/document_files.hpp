// Tests that write documents: a scratch folder of their own, documents read from files or
// from JSON text (relative URIs resolved in that folder), and files' bytes.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "gltf/document.hpp"
#include "io/byte_source.hpp"

namespace shrt::test {

inline std::string read_bytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

inline Document load(const std::filesystem::path& p) {
    std::string error;
    std::optional<Document> doc = load_document(p.string(), LoadOptions{}, error);
    EXPECT_TRUE(doc) << error;
    return doc ? std::move(*doc) : Document{};
}

class DocumentFiles : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
        dir = std::filesystem::temp_directory_path() /
              ("shrt-" + std::string(test->test_suite_name()) + "-" + std::to_string(::getpid()));
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
    }
    void TearDown() override { std::filesystem::remove_all(dir); }

    Document from_json(const std::string& text) {
        std::string error;
        std::optional<Document> doc = load_document_from(memory_source(text), "mem", dir, LoadOptions{}, error);
        EXPECT_TRUE(doc) << error;
        return doc ? std::move(*doc) : Document{};
    }

    std::filesystem::path dir;
};

}  // namespace shrt::test
