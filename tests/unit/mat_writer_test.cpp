// --mat (output/mat_writer.hpp): the file is read back with libmatio.
#include "output/mat_writer.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <matio.h>

namespace {

TEST(MatWriter, EveryRunIsAStructOfColumnsThatReadsBack) {
    const auto path = std::filesystem::temp_directory_path() /
                      ("csmp_mat_" + std::to_string(::getpid()) + ".mat");
    csmp::output::MatWriter w(path.string());
    ASSERT_TRUE(w.open()) << w.error();
    for (int run = 1; run <= 2; ++run) {
        csmp::output::RunHeader h;
        h.run = run;
        h.title = "RUN " + std::to_string(run);
        h.names = {"X", "C(1)"};
        h.recorded = {"Z"};
        w.begin_run(h);
        for (int k = 0; k < 3; ++k)
            w.row(0.5 * k, {run * 10.0 + k, -1.0 * k, 100.0 + k}, {});
        w.end_run({});
    }
    ASSERT_TRUE(w.close()) << w.error();

    mat_t* mat = Mat_Open(path.string().c_str(), MAT_ACC_RDONLY);
    ASSERT_NE(mat, nullptr);
    matvar_t* run2 = Mat_VarRead(mat, "run2");
    ASSERT_NE(run2, nullptr);
    auto column = [&](const char* field) {
        matvar_t* f = Mat_VarGetStructFieldByName(run2, field, 0);
        EXPECT_NE(f, nullptr) << field;
        std::vector<double> out;
        if (!f) return out;
        EXPECT_EQ(f->class_type, MAT_C_DOUBLE);
        const auto* d = static_cast<const double*>(f->data);
        out.assign(d, d + f->dims[0]);
        return out;
    };
    EXPECT_EQ(column("TIME"), (std::vector<double>{0.0, 0.5, 1.0}));
    EXPECT_EQ(column("X"), (std::vector<double>{20.0, 21.0, 22.0}));
    EXPECT_EQ(column("C_1"), (std::vector<double>{0.0, -1.0, -2.0})); // C(1) as an identifier
    EXPECT_EQ(column("Z"), (std::vector<double>{100.0, 101.0, 102.0}));
    matvar_t* title = Mat_VarGetStructFieldByName(run2, "title", 0);
    ASSERT_NE(title, nullptr);
    EXPECT_EQ(std::string(static_cast<const char*>(title->data), title->dims[1]), "RUN 2");
    Mat_VarFree(run2);
    matvar_t* run1 = Mat_VarReadInfo(mat, "run1");
    EXPECT_NE(run1, nullptr);
    Mat_VarFree(run1);

    Mat_Close(mat);
    std::filesystem::remove(path);
}

TEST(MatWriter, AFileThatCannotBeCreatedIsReported) {
    csmp::output::MatWriter w("/nonexistent/dir/x.mat");
    EXPECT_FALSE(w.open());
    EXPECT_NE(w.error().find("cannot write '/nonexistent/dir/x.mat': No such file"),
              std::string::npos)
        << w.error();
}

} // namespace
