#include "core/common/error.h"
#include "core/common/utf8.h"

#include <QTest>

using namespace dexplan;

class TestUtf8 : public QObject {
    Q_OBJECT
private slots:
    void invalidBytesAreShown_data();
    void invalidBytesAreShown();
    void prefixesEndOnCharacters_data();
    void prefixesEndOnCharacters();
    void errorMessagesAreUtf8();
};

void TestUtf8::invalidBytesAreShown_data()
{
    QTest::addColumn<QByteArray>("raw");
    QTest::addColumn<QByteArray>("expected");
    QTest::newRow("Latin-1") << QByteArray("W\xFCrfel") << QByteArray("W<0xFC>rfel");
    QTest::newRow("lone continuation") << QByteArray("a\x80z") << QByteArray("a<0x80>z");
    QTest::newRow("truncated at end") << QByteArray("a\xE2\x88") << QByteArray("a<0xE2><0x88>");
    QTest::newRow("overlong slash") << QByteArray("\xC0\xAF") << QByteArray("<0xC0><0xAF>");
    QTest::newRow("surrogate") << QByteArray("\xED\xA0\x80") << QByteArray("<0xED><0xA0><0x80>");
    QTest::newRow("beyond U+10FFFF") << QByteArray("\xF4\x90\x80\x80") << QByteArray("<0xF4><0x90><0x80><0x80>");
    QTest::newRow("valid kept") << QByteArray("\xC3\xA9 \xE2\x88\x91 \xF0\x9F\x98\x80") << QByteArray("\xC3\xA9 \xE2\x88\x91 \xF0\x9F\x98\x80");
}

void TestUtf8::invalidBytesAreShown()
{
    QFETCH(QByteArray, raw);
    QFETCH(QByteArray, expected);
    QCOMPARE(QByteArray::fromStdString(showInvalidUtf8(raw.toStdString())), expected);
}

void TestUtf8::prefixesEndOnCharacters_data()
{
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<int>("limit");
    QTest::addColumn<int>("length");
    QTest::newRow("ASCII") << QByteArray("abcdef") << 4 << 4;
    QTest::newRow("longer limit") << QByteArray("abc") << 10 << 3;
    QTest::newRow("inside é") << QByteArray("abc\xC3\xA9") << 4 << 3;
    QTest::newRow("after é") << QByteArray("abc\xC3\xA9z") << 5 << 5;
    QTest::newRow("inside an emoji") << QByteArray("a\xF0\x9F\x98\x80") << 3 << 1;
    QTest::newRow("at a stray byte") << QByteArray("ab\x80\x80z") << 3 << 2;
}

void TestUtf8::prefixesEndOnCharacters()
{
    QFETCH(QByteArray, text);
    QFETCH(int, limit);
    QFETCH(int, length);
    QCOMPARE(utf8Prefix(text.toStdString(), static_cast<std::size_t>(limit)), static_cast<std::size_t>(length));
}

void TestUtf8::errorMessagesAreUtf8()
{
    // A file named in Latin-1 and a quoted byte: shown, not passed on.
    const Error e{"/data/caf\xE9.json", "name", "found \"\xFF\", expected \xE2\x88\x91"};
    QCOMPARE(QByteArray::fromStdString(e.toString()),
             QByteArray("/data/caf<0xE9>.json: name: found \"<0xFF>\", expected \xE2\x88\x91"));
}

QTEST_APPLESS_MAIN(TestUtf8)
#include "tst_utf8.moc"
