// The page-level transparency group of a PDF written by Cairo, taken out (private to
// rotviz::render; GL-free and Cairo-free). Cairo gives every page a /Group entry. pdfTeX keeps
// one included PDF's page group for the page it lands on and warns for every other ("multiple
// pdfs with page group included in a single page"), so two rotviz figures on one LaTeX page
// warned. A rotviz page needs none: what it draws translucent lies in form XObjects that carry
// groups of their own, and the page is composited onto an opaque backdrop.
#pragma once

#include <string>

namespace rotviz::render {

// Blanks the /Group entry of each /Type /Page dictionary of `pdf` with spaces, so that no byte
// moves and the cross-reference table stays right. The objects are found as a PDF reader finds
// them, through the classic cross-reference table that `startxref` names; a file without one
// (a cross-reference stream) is left as it is. Returns how many groups were taken out.
int dropPageGroups(std::string& pdf);

}  // namespace rotviz::render
