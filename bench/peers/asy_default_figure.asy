// The default figure of rotviz (v_i = (1,-1,1)/sqrt3 -> v_f = (0,0,-1), about p = (0.707,
// 0.707, 0) by 125.26 degrees) in Asymptote's three module, as an author would draw it without
// rotviz: the Asymptote peer of bench/pdf_vs_peers.sh, seen from rotviz's default camera
// direction (colatitude 65, longitude 240). Asymptote works out the rotation (rotate) and the
// arc; with -render=0 it writes a vector PDF, its own hiding and its labels as outlines; with
// -render=N it rasterises the picture through OpenGL, which needs an X display (headless it
// exits 0 and writes nothing). Written for rotviz; CC0.
import three;
size(8cm);
currentprojection=orthographic(dir(65,240));
triple vi=(1,-1,1)/sqrt(3), vf=(0,0,-1), p=(1,1,0)/sqrt(2);
pen axis=gray(0.4);
draw(O--1.3X, axis, Arrow3); label("$x$", 1.3X, S);
draw(O--1.3Y, axis, Arrow3); label("$y$", 1.3Y, E);
draw(O--1.3Z, axis, Arrow3); label("$z$", 1.3Z, N);
draw(O-- -0.5X ^^ O-- -0.5Y ^^ O-- -0.5Z, axis);
real s=1/sqrt(3);
triple[] b={(0,0,0),(s,0,0),(s,0,s),(0,-s,0),(s,-s,0),(s,-s,s)};
int[][] faces={{0,2,1},{3,4,5},{0,1,4,3},{1,2,5,4},{0,3,5,2}};
transform3 T=rotate(125.26, O, p);
for (int[] f : faces) {
  path3 g=b[f[0]];
  for (int k=1; k<f.length; ++k) g=g--b[f[k]];
  g=g--cycle;
  draw(surface(g), lightblue+opacity(0.35), nolight);
  draw(g, blue+0.4bp);
  draw(surface(T*g), orange+opacity(0.5), nolight);
  draw(T*g, brown+0.4bp);
}
draw(O--p, red+1.2bp, Arrow3); label("$p$", p, NE);
draw(O--vi, blue+1.2bp, Arrow3); label("$v_i$", vi, N);
draw(O--vf, orange+1.2bp, Arrow3); label("$v_f$", vf, S);
draw(arc(O, vi, vf, p, CCW), black+0.9bp, Arrow3);
label("$\theta = 125.26^\circ$", 0.9*unit(vi+vf)+0.3*unit(cross(p,vi)), E);
