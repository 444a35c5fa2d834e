// dropPageGroups (pdf_page_group.hpp) on a PDF written by hand, with its cross-reference table
// counted by hand: the page's /Group goes, a form XObject's stays, nothing moves, and what
// only looks like a group (in a string, after a comment) is left alone.
#include "pdf_page_group.hpp"  // private to rotviz::render

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

namespace rotviz::render {
namespace {

// Objects in order, numbered from 1, with a classic cross-reference table and trailer.
std::string pdfOf(const std::vector<std::string>& objects) {
  std::string out = "%PDF-1.5\n";
  std::vector<std::size_t> offsets;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    offsets.push_back(out.size());
    out += std::to_string(i + 1) + " 0 obj\n" + objects[i] + "\nendobj\n";
  }
  const std::size_t xref = out.size();
  out += "xref\n0 " + std::to_string(objects.size() + 1) + "\n0000000000 65535 f \n";
  for (const std::size_t at : offsets) {
    char line[32];
    std::snprintf(line, sizeof line, "%010zu 00000 n \n", at);
    out += line;
  }
  out += "trailer\n<< /Size " + std::to_string(objects.size() + 1) +
         " /Root 1 0 R >>\nstartxref\n" + std::to_string(xref) + "\n%%EOF\n";
  return out;
}

const std::string kGroup = "<< /Type /Group /S /Transparency /I true /CS /DeviceRGB >>";

TEST(PdfPageGroup, ThePagesGroupGoesTheFormsStays) {
  const std::string pdf = pdfOf({
      "<< /Type /Catalog /Pages 2 0 R >>",
      "<< /Type /Pages /Kids [ 3 0 R ] /Count 1 /Group " + kGroup + " >>",
      "<< /Type /Page % 1\n   /Parent 2 0 R\n   /MediaBox [ 0 0 120 90 ]\n   /Contents 4 0 R\n"
      "   /Group <<\n      /Type /Group\n      /S /Transparency\n   >>\n   /Resources 5 0 R\n>>",
      "<< /Length 6 0 R >>\nstream\nq /x5 Do Q\nendstream",
      "<< /XObject << /x5 6 0 R >> /Note (a string with /Group << >> in it) >>",
      "<< /Type /XObject /Subtype /Form /BBox [ 0 0 120 90 ] /Group " + kGroup +
          " /Length 0 >>\nstream\n\nendstream",
  });
  std::string dropped = pdf;
  EXPECT_EQ(dropPageGroups(dropped), 1);
  ASSERT_EQ(dropped.size(), pdf.size()) << "no byte moves";
  const std::size_t page = dropped.find("/Type /Page %");
  const std::size_t pageEnd = dropped.find("endobj", page);
  ASSERT_NE(page, std::string::npos);
  EXPECT_EQ(dropped.substr(page, pageEnd - page).find("/Group"), std::string::npos)
      << dropped.substr(page, pageEnd - page);
  EXPECT_NE(dropped.substr(page, pageEnd - page).find("/Resources 5 0 R"), std::string::npos);
  // The /Pages node's, the string's and the form's are not a page's.
  EXPECT_NE(dropped.find("/Count 1 /Group " + kGroup), std::string::npos);
  EXPECT_NE(dropped.find("(a string with /Group << >> in it)"), std::string::npos);
  EXPECT_NE(dropped.find("/BBox [ 0 0 120 90 ] /Group " + kGroup), std::string::npos);
  // Every other byte is as it was, and the line breaks stay.
  for (std::size_t i = 0; i < pdf.size(); ++i) {
    if (dropped[i] != pdf[i]) {
      EXPECT_EQ(dropped[i], ' ') << i;
      EXPECT_GT(i, page);
      EXPECT_LT(i, pageEnd);
    }
  }
  // Once is enough.
  std::string again = dropped;
  EXPECT_EQ(dropPageGroups(again), 0);
  EXPECT_EQ(again, dropped);
}

TEST(PdfPageGroup, WhatItCannotReadIsLeftAsItIs) {
  for (std::string bytes : {std::string(), std::string("%PDF-1.5\nstartxref\n999999\n%%EOF\n"),
                            std::string("not a pdf"),
                            std::string("%PDF-1.7\n1 0 obj\n<< /Type /XRef >>\nendobj\n"
                                        "startxref\n9\n%%EOF\n")}) {
    const std::string before = bytes;
    EXPECT_EQ(dropPageGroups(bytes), 0);
    EXPECT_EQ(bytes, before);
  }
  // A dictionary cut short: nothing is blanked.
  std::string cut = pdfOf({"<< /Type /Page /Group << /S /Transparency"});
  const std::string before = cut;
  EXPECT_EQ(dropPageGroups(cut), 0);
  EXPECT_EQ(cut, before);
}

}  // namespace
}  // namespace rotviz::render
