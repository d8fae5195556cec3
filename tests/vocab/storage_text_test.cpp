// furrow's reader of cv::FileStorage's text formats (vocab/src/storage_text.hpp): the YAML styles
// DBoW2 (OpenCV), DBoW3 and hand-written files use, OpenCV's XML, and one-line errors with the
// line for what it refuses.
#include "storage_text.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "furrow/core/errors.hpp"

namespace furrow::vocab {
namespace {

/// The events as text: { key= 'scalar' [ 'item' ] }, each with its line when asked.
class EventRecorder : public StorageEvents {
 public:
  explicit EventRecorder(bool lines = false) : lines_(lines) {}
  void BeginMap(std::size_t line) override { Add("{", line); }
  void BeginSeq(std::size_t line) override { Add("[", line); }
  void Key(std::string_view key, std::size_t line) override { Add(std::string(key) + "=", line); }
  void Scalar(std::string_view value, std::size_t line) override {
    Add("'" + std::string(value) + "'", line);
  }
  void End(std::size_t) override { Add("}", 0); }
  std::string text;

 private:
  void Add(const std::string& token, std::size_t line) {
    if (!text.empty()) text += ' ';
    text += token;
    if (lines_ && line != 0) text += "@" + std::to_string(line);
  }
  bool lines_;
};

std::string YamlEvents(const std::string& text) {
  EventRecorder r;
  ParseYamlEvents(text, "t.yml", &r);
  return r.text;
}

std::string YamlEventsError(const std::string& text) {
  EventRecorder r;
  try {
    ParseYamlEvents(text, "t.yml", &r);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted: " + r.text;
}

std::string XmlEvents(const std::string& text) {
  EventRecorder r;
  ParseXmlEvents(text, "t.xml", &r);
  return r.text;
}

std::string XmlEventsError(const std::string& text) {
  EventRecorder r;
  try {
    ParseXmlEvents(text, "t.xml", &r);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted: " + r.text;
}

TEST(StorageYaml, ReadsWhatOpenCvWrites) {
  // cv::FileStorage's own layout: a directive, block maps, a sequence of flow maps that span
  // lines, keys written `key:value`, reals like `0.`, quoted strings.
  const std::string text =
      "%YAML:1.0\n---\nvocabulary:\n   k: 9\n   L: 3\n   nodes:\n"
      "      - { nodeId:1, parentId:0, weight:0.,\n"
      "          descriptor:\"212 176 \" }\n"
      "      - { nodeId:2, parentId:0, weight:5.0e-01, descriptor:\"1 2 \" }\n"
      "   words:\n      - { wordId:0, nodeId:2 }\n";
  EXPECT_EQ(YamlEvents(text),
            "{ vocabulary= { k= '9' L= '3' nodes= [ { nodeId= '1' parentId= '0' weight= '0.' "
            "descriptor= '212 176 ' } { nodeId= '2' parentId= '0' weight= '5.0e-01' descriptor= "
            "'1 2 ' } } words= [ { wordId= '0' nodeId= '2' } } } }");
  EventRecorder lines(true);
  ParseYamlEvents(text, "t.yml", &lines);
  EXPECT_NE(lines.text.find("descriptor=@8 '212 176 '@8"), std::string::npos) << lines.text;
  EXPECT_NE(lines.text.find("words=@10"), std::string::npos) << lines.text;
}

TEST(StorageYaml, ReadsTheBlockStyleAndStandardFlowStyle) {
  EXPECT_EQ(YamlEvents("a:\n  - x: 1\n    y: two words\n  - x: 2\n"),
            "{ a= [ { x= '1' y= 'two words' } { x= '2' } } }");
  // A sequence may sit at its key's column; a null value; nested sequences; comments.
  EXPECT_EQ(YamlEvents("# head\na:\n- 1   # one\n-\n- - 2\n  - 3\nb:\nc: {p: 1, q: [x, 'y z']}\n"),
            "{ a= [ '1' '' [ '2' '3' } } b= '' c= { p= '1' q= [ 'x' 'y z' } } }");
  EXPECT_EQ(YamlEvents("a: 1\r\nb: \"q\"\r\n"), "{ a= '1' b= 'q' }");  // CRLF
  EXPECT_EQ(YamlEvents("--- !!map\nm: !!opencv-matrix\n  rows: 1\n"), "{ m= { rows= '1' } }");
  EXPECT_EQ(YamlEvents("\"quoted key\": 1\n'it''s': 2\n"), "{ quoted key= '1' it's= '2' }");
  EXPECT_EQ(YamlEvents("a: 1\n...\ngarbage after the end: {\n"), "{ a= '1' }");
  EXPECT_EQ(YamlEvents(""), "");
  EXPECT_EQ(YamlEvents("%YAML 1.2\n---\n"), "");
  EXPECT_EQ(YamlEvents("just a scalar\n"), "'just a scalar'");
  EXPECT_EQ(YamlEvents("[1, 2, {a: b}]\n"), "[ '1' '2' { a= 'b' } }");
}

TEST(StorageYaml, UnescapesAndFoldsQuotedScalars) {
  EXPECT_EQ(YamlEvents("a: \"x\\ty\\\"z\\\\ \\u00e9\\x41\"\n"),
            "{ a= 'x\ty\"z\\ \xc3\xa9"
            "A' }");
  EXPECT_EQ(YamlEvents("a: \"one\n   two\n\n   three\"\n"), "{ a= 'one two\nthree' }");
  EXPECT_EQ(YamlEvents("a: \"joined\\\n   here\"\n"), "{ a= 'joinedhere' }");
  EXPECT_EQ(YamlEvents("a: 'single ''quoted'' # not a comment'\n"),
            "{ a= 'single 'quoted' # not a comment' }");
}

TEST(StorageYaml, RefusesWhatItDoesNotReadWithTheLine) {
  EXPECT_EQ(YamlEventsError("a: {b: 1,\n   c: 2\n"),
            "t.yml:line 3: the mapping opened at line 1 is not closed");
  EXPECT_EQ(YamlEventsError("a: [1, 2\n"),
            "t.yml:line 2: the sequence opened at line 1 is not closed");
  EXPECT_EQ(YamlEventsError("a: \"open\n"),
            "t.yml:line 2: the string opened at line 1 is not closed");
  EXPECT_EQ(YamlEventsError("a:\n\tb: 1\n"),
            "t.yml:line 2: tab in the indentation (YAML indents with spaces)");
  EXPECT_EQ(YamlEventsError("a: &x 1\n"),
            "t.yml:line 1: anchors and aliases (& *) are not supported");
  EXPECT_EQ(YamlEventsError("a: |\n  text\n"),
            "t.yml:line 1: block scalars (| >) are not supported");
  EXPECT_EQ(YamlEventsError("a: 1\n  b: 2\n"), "t.yml:line 2: unexpected indentation: b: 2");
  EXPECT_EQ(YamlEventsError("a: 1\nb\n"), "t.yml:line 2: expected KEY: VALUE, found b");
  EXPECT_EQ(YamlEventsError("a: {b: 1} c\n"), "t.yml:line 1: unexpected text after a value: c");
  EXPECT_EQ(YamlEventsError("a: {b 1}\n"), "t.yml:line 1: expected ':' after the key b 1");
  EXPECT_EQ(YamlEventsError("a: { :603 }\n"), "t.yml:line 1: empty key, found :603 }");
  EXPECT_EQ(YamlEventsError("a: - 1\n"),
            "t.yml:line 1: a block sequence cannot start on its key's line");
  EXPECT_EQ(YamlEventsError("a: \"\\q\"\n"),
            "t.yml:line 1: unknown escape \\\\q in a double-quoted string");
  EXPECT_EQ(YamlEventsError("a: 1\nb: \x01\n"),
            "t.yml:line 2: control byte \\x01: not a text file");
  EXPECT_EQ(YamlEventsError(std::string(200, '[')), "t.yml:line 1: nested deeper than 64 levels");
  std::string deep;
  for (int i = 0; i < 100; ++i)
    deep += std::string(static_cast<std::size_t>(2 * i), ' ') + "k:\n";
  EXPECT_EQ(YamlEventsError(deep), "t.yml:line 65: nested deeper than 64 levels");
}

TEST(StorageXml, ReadsWhatOpenCvWrites) {
  const std::string text =
      "<?xml version=\"1.0\"?>\n<opencv_storage>\n<vocabulary>\n  <k>9</k>\n"
      "  <nodes>\n    <_>\n      <nodeId>1</nodeId>\n"
      "      <descriptor>\"212 176 \"</descriptor></_>\n    <_><nodeId>2</nodeId></_></nodes>\n"
      "  <m type_id=\"opencv-matrix\"><rows>1</rows></m>\n"
      "  <!-- a comment -->\n  <e></e><f/>\n  <t>a &lt;&amp;&gt; &#65;&#x42;</t>\n"
      "</vocabulary>\n</opencv_storage>\n";
  EXPECT_EQ(XmlEvents(text),
            "{ vocabulary= { k= '9' nodes= [ { nodeId= '1' descriptor= '212 176 ' } { nodeId= '2' "
            "} } m= { rows= '1' } e= '' f= '' t= 'a <&> AB' } }");
  EXPECT_EQ(XmlEvents("<opencv_storage/>"), "");
}

TEST(StorageXml, RefusesMalformedXmlWithTheLine) {
  EXPECT_EQ(XmlEventsError("<root></root>"),
            "t.xml:line 1: the root element is <root>: an OpenCV XML file has <opencv_storage>");
  EXPECT_EQ(XmlEventsError("<opencv_storage>\n<a>1</b>\n</opencv_storage>"),
            "t.xml:line 2: </b> does not close <a> (line 2)");
  EXPECT_EQ(XmlEventsError("<opencv_storage>\n<a>\n<_>1</_><b>2</b></a></opencv_storage>"),
            "t.xml:line 3: <a> mixes <_> items and named elements");
  EXPECT_EQ(XmlEventsError("<opencv_storage><a>text<b/></a></opencv_storage>"),
            "t.xml:line 1: <a> mixes text and elements");
  EXPECT_EQ(XmlEventsError("<opencv_storage><a>&bogus;</a></opencv_storage>"),
            "t.xml:line 1: unknown entity &bogus;");
  EXPECT_EQ(XmlEventsError("<opencv_storage>\n<a>1</a>\n"),
            "t.xml:line 3: <opencv_storage> opened at line 1 is not closed");
  EXPECT_EQ(XmlEventsError("<opencv_storage><!-- open"),
            "t.xml:line 1: the comment opened at line 1 is not closed");
  std::string deep = "<opencv_storage>";
  for (int i = 0; i < 100; ++i)
    deep += "<a>";
  EXPECT_EQ(XmlEventsError(deep + "1"), "t.xml:line 1: nested deeper than 64 levels");
}

}  // namespace
}  // namespace furrow::vocab
