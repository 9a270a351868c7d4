#include "contour/io/polyline_csv.hpp"
#include "contour/atomic_file.hpp"
#include "contour/io/csv_limits.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>
#include <cmath>
#include <limits>

namespace contour {
namespace {

Result<std::vector<Polyline3>> parse(std::string_view text)
{
    return io::parse_polylines_csv(text, "P.csv");
}

void expect_error(std::string_view text, const std::string& message)
{
    const auto result = parse(text);
    ASSERT_FALSE(result.ok()) << "accepted: " << text;
    EXPECT_EQ(result.status().code(), Errc::parse);
    EXPECT_EQ(result.status().message(), message);
}

TEST(PolylineCsv, ConsecutiveRowsFormPolylinesInOrder)
{
    const auto result = parse("polyline_id,x,y,z\n7,0,0,0\n7,1,0,0\n7,1,1,0\n3,5,5,5\n3,6,5,5\n");
    ASSERT_TRUE(result.ok()) << result.status().to_string();
    ASSERT_EQ(result->size(), 2u);
    const Polyline3& first = (*result)[0];
    EXPECT_EQ(first.id, 7);
    EXPECT_FALSE(first.closed);
    ASSERT_EQ(first.points.size(), 3u);
    EXPECT_EQ(first.points[2], Vec3(1, 1, 0));
    EXPECT_EQ((*result)[1].id, 3);
    EXPECT_EQ((*result)[1].points[1], Vec3(6, 5, 5));
}

TEST(PolylineCsv, RepeatedFirstVertexClosesThePolylineAndIsStoredOnce)
{
    const auto result = parse("polyline_id,x,y,z\n1,0,0,0\n1,1,0,0\n1,1,1,0\n1,0,0,0\n");
    ASSERT_TRUE(result.ok()) << result.status().to_string();
    const Polyline3& square = result->front();
    EXPECT_TRUE(square.closed);
    EXPECT_EQ(square.points.size(), 3u);
    EXPECT_EQ(square.segment_count(), 3u);
}

TEST(PolylineCsv, AcceptsBomCrlfSpacesPlusSignsTrailingBlankLinesAndWideIds)
{
    const auto result = parse(
        "\xEF\xBB\xBFpolyline_id , x,y ,z\r\n"
        " 9223372036854775807 , 1.5 ,\t-2e3, +3 \r\n"
        "9223372036854775807,4,5,6\r\n"
        "-9223372036854775808,0,0,0\r\n-9223372036854775808,1,0,0\r\n"
        "\r\n  \n");
    ASSERT_TRUE(result.ok()) << result.status().to_string();
    ASSERT_EQ(result->size(), 2u);
    EXPECT_EQ((*result)[0].id, std::numeric_limits<int64_t>::max());
    EXPECT_EQ((*result)[0].points[0], Vec3(1.5, -2000.0, 3.0));
    EXPECT_EQ((*result)[1].id, std::numeric_limits<int64_t>::min());
    EXPECT_TRUE(parse("polyline_id,x,y,z\n1,0,0,0\n1,1,0,0").ok()) << "no newline at the end";
}

TEST(PolylineCsv, HeaderAndFieldCountErrorsNameFileAndLine)
{
    expect_error("", "P.csv: empty file, expected the header 'polyline_id,x,y,z'");
    expect_error("\n\n", "P.csv: empty file, expected the header 'polyline_id,x,y,z'");
    expect_error("id,x,y,z\n1,0,0,0\n", "P.csv:1: header must be 'polyline_id,x,y,z'");
    expect_error("polyline_id,x,y\n1,0,0\n", "P.csv:1: header must be 'polyline_id,x,y,z'");
    expect_error("polyline_id,x,y,z,\n", "P.csv:1: header must be 'polyline_id,x,y,z'");
    expect_error("\npolyline_id,x,y,z\n", "P.csv:1: header must be 'polyline_id,x,y,z'");
    expect_error("polyline_id,x,y,z\n", "P.csv: no polylines");
    expect_error("polyline_id,x,y,z\n1,0,0,0\n1,0,0\n", "P.csv:3: expected 4 fields, got 3");
    expect_error("polyline_id,x,y,z\n1,0,0,0,0\n", "P.csv:2: expected 4 fields, got 5");
    expect_error("polyline_id,x,y,z\n1,0,0,0\n\n1,1,0,0\n", "P.csv:3: empty line");
}

TEST(PolylineCsv, NumberErrorsQuoteTheField)
{
    expect_error("polyline_id,x,y,z\n1,0,0,0\n1,0,0,0\n1,0,0,0\n1,0,0,0\n1,0,0,0\n1,0,0,abc\n",
                 "P.csv:7: z is not a number: 'abc'");
    expect_error("polyline_id,x,y,z\n1,1e,0,0\n", "P.csv:2: x is not a number: '1e'");
    expect_error("polyline_id,x,y,z\n1,1,2 3,0\n", "P.csv:2: y is not a number: '2 3'");
    expect_error("polyline_id,x,y,z\n1,0,,0\n", "P.csv:2: y is empty");
    expect_error("polyline_id,x,y,z\n1,1e400,0,0\n", "P.csv:2: x is out of range: '1e400'");
    expect_error("polyline_id,x,y,z\n1,\"1\",0,0\n", "P.csv:2: x is not a number: '\"1\"'");
    expect_error("polyline_id,x,y,z\n1,1,0,0\r\r\n", "P.csv:2: z is not a number: '0\\x0d'");
    expect_error("polyline_id,x,y,z\n1,1,\xC3\xA9,0\n", "P.csv:2: y is not a number: '\\xc3\\xa9'");
    expect_error("polyline_id,x,y,z\n1.5,0,0,0\n", "P.csv:2: polyline_id is not an integer: '1.5'");
    expect_error("polyline_id,x,y,z\n9223372036854775808,0,0,0\n",
                 "P.csv:2: polyline_id is out of range: '9223372036854775808'");
    expect_error("polyline_id,x,y,z\n1,0,0,0\n1," + std::string(100, '7') + "x,0,0\n",
                 "P.csv:3: x is not a number: '" + std::string(40, '7') + "...'");
}

TEST(PolylineCsv, RefusesNanAndInfinity)
{
    for (const char* value : {"nan", "NaN", "inf", "-inf", "infinity", "-nan(1)"}) {
        expect_error(std::string("polyline_id,x,y,z\n1,0,0,0\n1,0,0,0\n1,0,0,0\n1,0,0,0\n1,0,0,0\n1,0,0,0\n1,0,0,0\n"
                                 "1,0,") +
                         value + ",0\n",
                     "P.csv:9: coordinate is not finite");
    }
}

TEST(PolylineCsv, IdsMustBeContiguousAndPolylinesNeedTwoVertices)
{
    std::string text = "polyline_id,x,y,z\n";
    for (int row = 2; row < 30; ++row) text += std::to_string(row < 20 ? 4 : 5) + "," + std::to_string(row) + ",0,0\n";
    expect_error(text + "4,0,0,0\n", "P.csv:30: polyline 4 appears again after other polylines");
    expect_error("polyline_id,x,y,z\n1,0,0,0\n1,1,0,0\n2,5,5,5\n3,0,0,0\n3,1,0,0\n",
                 "P.csv:4: polyline 2 has only one vertex");
    expect_error("polyline_id,x,y,z\n1,0,0,0\n1,1,0,0\n2,5,5,5\n", "P.csv:4: polyline 2 has only one vertex");
    expect_error("polyline_id,x,y,z\n2,5,5,5\n2,5,5,5\n", "P.csv:2: polyline 2 has only one vertex");
    expect_error("polyline_id,x,y,z\n2,0,0,0\n2,1,0,0\n2,0,0,0\n",
                 "P.csv:2: polyline 2 is closed but has only 2 distinct vertices");
}

TEST(PolylineCsv, RoundTripKeepsEveryDoubleAtMineGridScale)
{
    Polyline3 contact;
    contact.id = 12;
    contact.points = {{520000.123456789, 6700000.987654321, 1000.000000001},
                      {520000.1 + 1e-9, 6700000.3, -0.0},
                      {std::nextafter(520000.0, 1e9), 0.1 + 0.2, 5e-324},
                      {-1.7976931348623157e308, 2.2250738585072014e-308, 1e22}};
    Polyline3 loop;
    loop.id = -3;
    loop.closed = true;
    loop.points = {{0, 0, 0}, {1.0 / 3.0, 0, 0}, {0, 2.0 / 3.0, 0}};
    const std::vector<Polyline3> written = {contact, loop};

    const auto dir = testing::scratch_dir("polyline_csv_round_trip");
    const std::string path = (dir / "P.csv").string();
    ASSERT_TRUE(io::write_polylines_csv(path, written).ok());
    const auto read = io::read_polylines_csv(path);
    ASSERT_TRUE(read.ok()) << read.status().to_string();
    ASSERT_EQ(read->size(), written.size());
    for (size_t i = 0; i < written.size(); ++i) {
        EXPECT_EQ((*read)[i].id, written[i].id);
        EXPECT_EQ((*read)[i].closed, written[i].closed);
        ASSERT_EQ((*read)[i].points.size(), written[i].points.size());
        for (size_t j = 0; j < written[i].points.size(); ++j) {
            for (int axis = 0; axis < 3; ++axis) {
                // Bitwise: the sign of -0.0 and the last bit of every value survive.
                EXPECT_EQ(std::signbit((*read)[i].points[j][axis]), std::signbit(written[i].points[j][axis]));
                EXPECT_EQ((*read)[i].points[j][axis], written[i].points[j][axis]) << i << " " << j << " " << axis;
            }
        }
    }
    const auto text = read_file(path);
    ASSERT_TRUE(text.ok());
    EXPECT_NE(text->find("12,520000.123456789,6700000.987654321,"), std::string::npos) << *text;
    EXPECT_NE(text->find("-3,0,0,0\n-3,0.3333333333333333,0,0\n-3,0,0.6666666666666666,0\n-3,0,0,0\n"),
              std::string::npos)
        << "a closed polyline is written with its first vertex repeated:\n"
        << *text;
}

TEST(PolylineCsv, WriterRefusesWhatTheReaderWouldRefuseOrReadDifferently)
{
    const auto refused = [](std::vector<Polyline3> polylines) {
        return io::format_polylines_csv(polylines).status().code() == Errc::invalid_argument;
    };
    Polyline3 ok;
    ok.id = 1;
    ok.points = {{0, 0, 0}, {1, 0, 0}};
    EXPECT_TRUE(io::format_polylines_csv(std::vector{ok}).ok());
    EXPECT_TRUE(refused({}));
    EXPECT_TRUE(refused({ok, ok})) << "repeated id";
    Polyline3 single = ok;
    single.points.pop_back();
    EXPECT_TRUE(refused({single}));
    Polyline3 closed_pair = ok;
    closed_pair.closed = true;
    EXPECT_TRUE(refused({closed_pair}));
    Polyline3 ring = ok;
    ring.points = {{0, 0, 0}, {1, 0, 0}, {0, 0, 0}};
    EXPECT_TRUE(refused({ring})) << "open but would read back as closed";
    Polyline3 not_finite = ok;
    not_finite.points[1].y() = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(refused({not_finite}));

    const auto dir = testing::scratch_dir("polyline_csv_refused");
    EXPECT_EQ(io::write_polylines_csv((dir / "P.csv").string(), std::vector{single}).code(), Errc::invalid_argument);
    EXPECT_TRUE(std::filesystem::is_empty(dir)) << "nothing written when refused";
}

TEST(PolylineCsv, FileErrorsAreIoAndOversizeIsRefusedBeforeReading)
{
    const auto dir = testing::scratch_dir("polyline_csv_files");
    const auto missing = io::read_polylines_csv((dir / "missing.csv").string());
    EXPECT_EQ(missing.status().code(), Errc::io);
    EXPECT_EQ(missing.status().message().find('\n'), std::string::npos);

    // A sparse file one byte over the limit: refused from its size, never read.
    const std::string big = (dir / "big.csv").string();
    const int fd = ::open(big.c_str(), O_CREAT | O_WRONLY, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::ftruncate(fd, io::kMaxCsvBytes + 1), 0);
    ::close(fd);
    EXPECT_EQ(io::read_polylines_csv(big).status().code(), Errc::out_of_memory);

    // The same for an in-memory buffer (pages of the mapping are never touched).
    const size_t size = static_cast<size_t>(io::kMaxCsvBytes) + 1;
    void* mapping = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    ASSERT_NE(mapping, MAP_FAILED);
    const auto oversize = parse(std::string_view(static_cast<const char*>(mapping), size));
    EXPECT_EQ(oversize.status().code(), Errc::out_of_memory);
    EXPECT_EQ(oversize.status().message(), "P.csv: larger than the limit of 268435456 bytes");
    ::munmap(mapping, size);
}

TEST(PolylineCsv, MessagesStayOneLineWhateverTheName)
{
    const auto result = io::parse_polylines_csv("polyline_id,x,y,z\n", "odd\nname.csv");
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.status().message(), "odd\\x0aname.csv: no polylines");
}

}  // namespace
}  // namespace contour
