#include "core/common/json_writer.h"

#include <QTest>

#include <nlohmann/json.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

using namespace dexplan;
using Layout = JsonWriter::Layout;

class TestJsonWriter : public QObject {
    Q_OBJECT
private slots:
    void layoutsNest();
    void emptyContainers();
    void numbersRoundTrip_data();
    void numbersRoundTrip();
    void numbersStayFloatingPoint();
    void nonFiniteIsNull();
    void stringsAreEscaped();
    void invalidUtf8IsReplaced_data();
    void invalidUtf8IsReplaced();
};

void TestJsonWriter::layoutsNest()
{
    std::string out;
    JsonWriter w(out);
    w.beginObject();
    w.key("a").value(1);
    w.key("list").beginArray();
    w.beginObject(Layout::Inline);
    w.key("x").beginArray(Layout::Lines); // inside an inline object: stays on the line
    w.value(true);
    w.null();
    w.endArray();
    w.endObject();
    w.endArray();
    w.endObject();
    QCOMPARE(QString::fromStdString(out), QString("{\n \"a\": 1,\n \"list\": [\n  {\"x\": [true, null]}\n ]\n}"));
}

void TestJsonWriter::emptyContainers()
{
    std::string out;
    JsonWriter w(out);
    w.beginObject();
    w.key("o").beginObject();
    w.endObject();
    w.key("a").beginArray(Layout::Inline);
    w.endArray();
    w.endObject();
    QCOMPARE(QString::fromStdString(out), QString("{\n \"o\": {},\n \"a\": []\n}"));
    QVERIFY(nlohmann::json::parse(out).at("o").empty());
}

void TestJsonWriter::numbersRoundTrip_data()
{
    QTest::addColumn<double>("value");
    QTest::newRow("tenth") << 0.1;
    QTest::newRow("third") << 1.0 / 3.0;
    QTest::newRow("negative zero") << -0.0;
    QTest::newRow("tiny") << 4.9e-324;
    QTest::newRow("huge") << 1.7976931348623157e308;
    QTest::newRow("millimetre") << 1e-3;
    QTest::newRow("pi") << 3.141592653589793;
    QTest::newRow("large integer") << 1e20;
}

void TestJsonWriter::numbersRoundTrip()
{
    QFETCH(double, value);
    std::string out;
    JsonWriter::appendNumber(out, value);
    const double back = nlohmann::json::parse(out).get<double>();
    QCOMPARE(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(value));
}

void TestJsonWriter::numbersStayFloatingPoint()
{
    std::string out;
    JsonWriter::appendNumber(out, 2.0);
    QCOMPARE(QString::fromStdString(out), QString("2.0"));
    QVERIFY(nlohmann::json::parse(out).is_number_float());
    out.clear();
    JsonWriter w(out);
    w.value(static_cast<long long>(-12345678901234));
    QCOMPARE(QString::fromStdString(out), QString("-12345678901234"));
}

void TestJsonWriter::nonFiniteIsNull()
{
    for (const double v : {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::quiet_NaN()}) {
        std::string out;
        JsonWriter::appendNumber(out, v);
        QCOMPARE(QString::fromStdString(out), QString("null"));
    }
}

void TestJsonWriter::stringsAreEscaped()
{
    const std::string raw = std::string("quote\" back\\ nl\n tab\t cr\r bell\a nul") + '\0' + " é ∑ 😀";
    std::string out;
    JsonWriter::appendString(out, raw);
    QVERIFY(out.find('\n') == std::string::npos);
    QVERIFY(out.find("\\u0007") != std::string::npos);
    QCOMPARE(nlohmann::json::parse(out).get<std::string>(), raw);
}

void TestJsonWriter::invalidUtf8IsReplaced_data()
{
    QTest::addColumn<QByteArray>("raw");
    QTest::addColumn<QByteArray>("expected");
    const QByteArray r = "\xEF\xBF\xBD";
    QTest::newRow("lone continuation") << QByteArray("a\x80z") << "a" + r + "z";
    QTest::newRow("truncated at end") << QByteArray("a\xE2\x88") << "a" + r + r;
    QTest::newRow("overlong slash") << QByteArray("\xC0\xAF") << r + r;
    QTest::newRow("surrogate") << QByteArray("\xED\xA0\x80") << r + r + r;
    QTest::newRow("beyond U+10FFFF") << QByteArray("\xF4\x90\x80\x80") << r + r + r + r;
    QTest::newRow("valid kept") << QByteArray("\xE2\x88\x91") << QByteArray("\xE2\x88\x91");
}

void TestJsonWriter::invalidUtf8IsReplaced()
{
    QFETCH(QByteArray, raw);
    QFETCH(QByteArray, expected);
    std::string out;
    JsonWriter::appendString(out, raw.toStdString());
    // The output is valid UTF-8: a strict parser accepts it.
    const std::string back = nlohmann::json::parse(out).get<std::string>();
    QCOMPARE(QByteArray::fromStdString(back), expected);
}

QTEST_APPLESS_MAIN(TestJsonWriter)
#include "tst_json_writer.moc"
