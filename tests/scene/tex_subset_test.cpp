// The TeX a scene may hand a document (tex_subset.hpp): the math an author writes passes, and
// every form that reads or writes files, runs commands, defines anything or breaks the document
// around it is refused, naming what it met. A scene with such TeX is refused at its key, unless
// its author's own --raw-tex trusts it. (pipeline/tex_typeset_test.cpp typesets what passes.)
#include "rotviz/scene/tex_subset.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "rotviz/scene/scene_file.hpp"

namespace rotviz {
namespace {

std::string refusal(const std::string& tex) {
  const Result<void> ok = checkTexSubset(tex);
  EXPECT_FALSE(ok.ok()) << tex;
  return ok.ok() ? std::string() : ok.error().message();
}

TEST(TexSubset, TheMathAuthorsWritePasses) {
  for (const char* tex : {"v_i",
                          "\\mathbf{v}_i",
                          "\\boldsymbol{v}_{i}",
                          "\\hat{\\mathbf{n}}",
                          "\\theta = 125.26^{\\circ}",
                          "\\vartheta",
                          "\\frac{1}{2}",
                          "\\frac12",
                          "\\sqrt{2}",
                          "\\sqrt[3]{x}",
                          "T_2 T_1",
                          "T_{2} \\cdot T_{1}",
                          "a \\times b",
                          "v_{i}^{(0)}",
                          "x'",
                          "x''^2",
                          "x_a'",
                          "\\{a\\}",
                          "a\\,b\\;c\\:d\\!e\\ f",
                          "\\text{after } T",
                          "\\text{Größe}",
                          "\\bar{x} \\tilde{y} \\vec{z} \\dot{q}",
                          "\\|v\\| \\leq 1",
                          "\\sin\\theta",
                          "R(\\mathbf{n}, \\theta)",
                          "[0, \\pi]",
                          "-\\infty < x",
                          "\\mathrm{d}t",
                          "\\_\\#\\$\\%\\&",
                          "{}",
                          "x^\\prime",
                          "e^{i\\pi} + 1 = 0",
                          "x^\\alpha",
                          "x^{\\sum}",
                          "\\hat{\\,}",
                          "\\text{Øre, café}"}) {
    const Result<void> ok = checkTexSubset(tex);
    EXPECT_TRUE(ok.ok()) << tex << ": " << (ok.ok() ? "" : ok.error().message());
  }
}

// Each way a scene from elsewhere could reach into the document, named in the refusal.
TEST(TexSubset, WhatReachesIntoTheDocumentIsRefusedByName) {
  const std::vector<std::pair<std::string, std::string>> hostile = {
      {"v$\\input{/etc/passwd}$", "'$'"},
      {"\\input{/etc/passwd}", "\\input"},
      {"\\include{secret}", "\\include"},
      {"\\immediate\\write18{touch pwned}", "\\immediate"},
      {"\\write18{ls}", "\\write"},
      {"\\openin5=secret", "\\openin"},
      {"\\read5 to\\x", "\\read"},
      {"\\catcode`\\@=11", "\\catcode"},
      {"\\def\\x{y}", "\\def"},
      {"\\let\\x\\relax", "\\let"},
      {"\\csname end\\endcsname", "\\csname"},
      {"\\iffalse", "\\iffalse"},
      {"\\ifx a b", "\\ifx"},
      {"\\end{document}", "\\end"},
      {"\\newcommand{\\x}{y}", "\\newcommand"},
      {"\\usepackage{shellesc}", "\\usepackage"},
      {"\\makeatletter", "\\makeatletter"},
      {"\\@gobble", "\\@"},
      {"x \\\\ y", "\\\\"},
      {"a % the rest of the line\n", "'%'"},
      {"#1", "'#'"},
      {"a & b", "'&'"},
      {"a~b", "'~'"},
      {"a\x01", "0x01"},
      {"\\text{\\input{x}}", "'\\'"},
      {"\\text{a_b}", "'_'"},
      {"\\text{a}b}", "a } without its {"},
      {"\\sqrt[\\input{x}]{2}", "\\input"},
      {"\\mathbf\\input", "\\input"},
      {"\\mathbf\\frac", "\\frac as an argument"},
      {"\\frac{1}", "\\frac without its argument"},
      {"x^", "^ without its argument"},
      {"x^a^b", "double superscript"},
      {"x_a_b", "double subscript"},
      {"x^2'", "double superscript"},
      {"x'_a'", "double superscript"},
      {"{a", "a { without its }"},
      {"a}{", "a } without its {"},
      {"θ", "beyond ASCII"},
      {"\\text{Ð}", "in \\text"},
      {"x^\\sum", "\\sum as an argument"},
      {"\\hat\\ldots", "\\ldots as an argument"},
      {"x_\\,", "\\, as an argument"},
      {"x_\\text{a}", "\\text as an argument"},
      {std::string(20, '{') + std::string(20, '}'), "nested more than"},
  };
  for (const auto& [tex, named] : hostile) {
    const std::string message = refusal(tex);
    EXPECT_NE(message.find(named), std::string::npos) << tex << ": " << message;
  }
}

// A scene's TeX is held to the subset at its key; --raw-tex (SceneTrust::rawTex) lets an
// author's own through, braces still matched.
TEST(TexSubset, ASceneIsRefusedAtItsKeyUnlessItsTexIsTrusted) {
  const std::string text =
      R"({"objects": [{"type": "label", "at": [0, 0, 1], "label": "x",
                       "tex": "x\\input{/etc/passwd}"}]})";
  const Result<SceneFile> refused = parseScene(text, "fig.json", "/scenes");
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message().rfind("fig.json: objects[0].tex: \\input is not in", 0), 0u)
      << refused.error().message();
  const Result<SceneFile> trusted = parseScene(text, "fig.json", "/scenes", {"", true});
  EXPECT_TRUE(trusted.ok()) << trusted.error().message();
  const Result<SceneFile> builtIn = parseScene(
      R"({"labels": {"v_i": {"tex": "\\immediate\\write18{id}"}}})", "fig.json", "/scenes");
  ASSERT_FALSE(builtIn.ok());
  EXPECT_NE(builtIn.error().message().find("labels.v_i.tex: \\immediate"), std::string::npos)
      << builtIn.error().message();
  EXPECT_FALSE(
      parseScene(text.substr(0, text.size() - 4) + "}\"}]}", "fig.json", "/scenes", {"", true})
          .ok());
}

// Control characters reach neither a figure nor a document: a label's text, its TeX and a title
// holding one are refused, raw TeX too.
TEST(TexSubset, ControlCharactersAreRefusedEverywhere) {
  for (const char* text :
       {R"({"title": "a\u0001b"})", R"({"title": "line\nbreak"})",
        R"({"objects": [{"type": "label", "at": [0, 0, 1], "label": "a\u001bb"}]})",
        R"({"objects": [{"type": "label", "at": [0, 0, 1], "label": "a", "tex": "a\u0000"}]})",
        R"({"labels": {"v_i": "v\u0085"}})"}) {
    for (const bool raw : {false, true}) {
      const Result<SceneFile> scene = parseScene(text, "fig.json", "/scenes", {"", raw});
      ASSERT_FALSE(scene.ok()) << text;
      EXPECT_NE(scene.error().message().find("control character U+00"), std::string::npos)
          << scene.error().message();
    }
  }
}

}  // namespace
}  // namespace rotviz
