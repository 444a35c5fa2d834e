# Writes cases.json, the bad-input corpus (see README.md). Edit here, run, commit both.
import json
M = "0.211325,0.788675,0.57735,0.788675,0.211325,-0.57735,-0.57735,0.57735,-0.57735"
cases = [
 # rotation specs, through solve
 ("solve: zero axis", ["solve","--axis","0,0,0","--angle","30"], "--axis"),
 ("solve: axis with two numbers", ["solve","--axis","1,0","--angle","30"], "--axis"),
 ("solve: axis without angle", ["solve","--axis","1,0,0"], "--axis: needs angle"),
 ("solve: angle without axis", ["solve","--angle","30"], "--angle: needs axis"),
 ("solve: angle with a unit typo", ["solve","--axis","1,0,0","--angle","30dge"], "--angle"),
 ("solve: angle nan", ["solve","--axis","1,0,0","--angle","nan"], "--angle"),
 ("solve: angle overflows", ["solve","--axis","1,0,0","--angle","1e999"], "--angle"),
 ("solve: zero from-vector", ["solve","--from","0,0,0","--to","1,0,0"], "--from"),
 ("solve: from without to", ["solve","--from","1,0,0"], "--from: needs to"),
 ("solve: matrix of eight numbers", ["solve","--matrix","1,0,0,0,1,0,0,0"], "--matrix"),
 ("solve: matrix not orthogonal", ["solve","--matrix","2,0,0,0,1,0,0,0,1"], "--matrix"),
 ("solve: matrix with nan", ["solve","--matrix","1,0,0,0,1,0,0,0,nan"], "--matrix"),
 ("solve: zero quaternion", ["solve","--quat","0,0,0,0"], "--quat"),
 ("solve: quaternion of three numbers", ["solve","--quat","1,2,3"], "--quat"),
 ("solve: euler with two angles", ["solve","--euler","XYZ:1,2"], "--euler"),
 ("solve: euler unknown sequence", ["solve","--euler","QQQ:1,2,3"], "--euler"),
 ("solve: rotation spec without angle", ["solve","--rotation","axis=1,0,0"], "angle"),
 ("solve: rotation spec unknown key", ["solve","--rotation","axis=1,0,0;angle=30;bogus=1"], "bogus"),
 ("solve: rotation spec misspelt key", ["solve","--rotation","axsi=1,0,0;angle=30"], "axsi"),
 ("solve: rotation spec duplicate key", ["solve","--rotation","axis=1,0,0;angle=30;axis=0,1,0"], "axis"),
 ("solve: two forms at once", ["solve","--axis","1,0,0","--angle","30","--from","1,0,0","--to","0,1,0"], "--from"),
 ("solve: sigma 2", ["solve","--axis","1,0,0","--angle","30","--sigma","2"], "--sigma"),
 ("solve: negative tolerance", ["solve","--matrix",M,"--tol","-1"], "--tol"),
 ("solve: empty rotation spec", ["solve","--rotation",""], "--rotation"),
 ("solve: half-turn axis not perpendicular", ["solve","--from","1,0,0","--to","-1,0,0","--half-turn-axis","1,0,0"], "--half-turn-axis"),
 ("solve: unknown flag", ["solve","--spin","3"], "--spin"),
 ("unknown command", ["spin"], "spin"),
 # render flags
 ("render: zero width", ["render","--size","0x10","-o","out.png"], "--size"),
 ("render: size not WxH", ["render","--size","abc","-o","out.png"], "--size"),
 ("render: side beyond the context", ["render","--size","20000x100","-o","out.png"], "16384"),
 ("render: pixels beyond the limit", ["render","--size","10000x10000","-o","out.png"], "--size: \"10000x10000\" is 100000000 pixels, more than the limit of 67108864"),
 ("render: 16384 squared", ["render","--size","16384x16384","-o","out.png"], "--size"),
 # what users typed: a suggestion for a misspelt flag, a hint for a split spec
 ("solve: misspelt flag", ["solve","--axsi","0,0,1","--angle","90"], "unknown option --axsi (did you mean --axis?)"),
 ("render: misspelt flag with a value", ["render","--sizee=10x10"], "unknown option --sizee (did you mean --size?)"),
 ("solve: rotation spec split by the shell", ["solve","--rotation","axis=0,0,1","angle=90"], "quote the whole spec, as in --rotation 'axis=0,0,1;angle=90'"),
 ("solve: a stray value", ["solve","--axis","0,0,1","--angle","1","2"], "unexpected argument \"2\""),
 ("solve: improper=maybe", ["solve","--rotation","axis=0,0,1;angle=30;improper=maybe"], "expected no value, true or false"),
 ("solve: pi in degrees", ["solve","--axis","0,0,1","--angle","pi/2deg"], "--angle"),
 ("render: unknown colour", ["render","--background","blu","-o","out.png"], "--background"),
 ("render: zero samples", ["render","--samples","0","-o","out.png"], "--samples"),
 ("render: too many samples", ["render","--samples","1000","-o","out.png"], "--samples"),
 ("render: view with one number", ["render","--view","30","-o","out.png"], "--view"),
 ("render: elevation beyond 90", ["render","--view","0,95","-o","out.png"], "--view"),
 ("render: zero vector", ["render","--vector","0,0,0","-o","out.png"], "--vector"),
 ("render: zero font scale", ["render","--font-scale","0","-o","out.png"], "--font-scale"),
 ("render: unknown compression", ["render","--compression","turbo","-o","out.png"], "--compression"),
 ("render: output folder is a file", ["render","-o","ok.png/out.png"], "ok.png is not a folder"),
 ("render: manifest folder is a file", ["render","-o","out.png","--manifest","ok.png/m.json"], "ok.png is not a folder"),
 ("render: output is a folder", ["render","-o","a-folder"], "a-folder"),
 ("render: mesh and no mesh", ["render","--mesh","points-only.obj","--no-mesh","-o","out.png"], "--no-mesh"),
 # meshes
 ("mesh: missing file", ["render","--mesh","missing.obj","-o","out.png"], "missing.obj"),
 ("mesh: binary garbage with .ply", ["render","--mesh","garbage.ply","-o","out.png"], "garbage.ply"),
 ("mesh: garbage with .glb", ["render","--mesh","garbage.glb","-o","out.png"], "garbage.glb"),
 ("mesh: zero-size file", ["render","--mesh","empty.stl","-o","out.png"], "empty.stl"),
 ("mesh: NaN vertex", ["render","--mesh","nan-vertex.stl","-o","out.png"], "nan-vertex.stl"),
 ("mesh: infinite vertex", ["render","--mesh","inf-vertex.obj","-o","out.png"], "inf-vertex.obj"),
 ("mesh: truncated binary STL", ["render","--mesh","truncated.stl","-o","out.png"], "truncated.stl"),
 ("mesh: huge index", ["render","--mesh","huge-index.obj","-o","out.png"], "huge-index.obj"),
 ("mesh: points without faces", ["render","--mesh","points-only.obj","-o","out.png"], "points-only.obj"),
 ("mesh: truncated OBJ", ["render","--mesh","truncated.obj","-o","out.png"], "truncated.obj"),
 ("mesh: degenerate triangle only", ["render","--mesh","degenerate.obj","-o","out.png"], "degenerate.obj"),
 ("mesh: malformed OFF (fuzzer find: assimp asserted in triangulation)", ["render","--mesh","bad-primitive-types.off","-o","out.png"], "bad-primitive-types.off"),
 ("mesh: a folder", ["render","--mesh","a-folder","-o","out.png"], "a-folder"),
 # output names of a format rotviz does not write: never PNG bytes under them
 ("render: EPS output", ["render","-o","fig.eps"], "-o: fig.eps: is a .eps file"),
 ("render: PostScript output, upper case", ["render","-o","FIG.PS"], ".ps"),
 ("render: JPEG output", ["render","-o","fig.jpg"], ".jpg"),
 ("render: output without extension", ["render","-o","figure"], "figure: has no extension"),
 ("animate: frames of EPS", ["animate","--frames","2","-o","f%d.eps"], ".eps"),
 ("diff: JPEG diff image", ["diff","ok.png","ok-other.png","--diff-out","d.jpg"], "--diff-out: d.jpg"),
 # animate
 ("animate: zero frames", ["animate","--frames","0","-o","f%d.png"], "--frames"),
 ("animate: no frame number", ["animate","--frames","3","-o","same.png"], "same.png"),
 ("animate: two frame numbers", ["animate","--frames","3","-o","f%d_%d.png"], "f%d_%d.png"),
 ("animate: range beyond the sequence", ["animate","--frames","5","--range","2:9","-o","f%d.png"], "--range"),
 ("animate: shard index too large", ["animate","--frames","5","--shard","3/3","-o","f%d.png"], "--shard"),
 ("animate: shard auto outside Slurm", ["animate","--frames","5","--shard","auto","-o","f%d.png"], "SLURM_ARRAY_TASK_ID"),
 ("animate: unknown easing", ["animate","--frames","3","--easing","bouncy","-o","f%d.png"], "--easing"),
 ("animate: video format", ["animate","--frames","3","--video","a.avi","-o","f%d.png"], "--video"),
 ("animate: frames beyond the limit", ["animate","--frames","200000","-o","f%d.png"], "100000"),
 ("animate: negative fps", ["animate","--frames","3","--fps","-1","-o","f%d.png"], "--fps"),
 ("animate: orbit nan", ["animate","--frames","3","--orbit","nan","-o","f%d.png"], "--orbit"),
 ("animate: output folder is a file", ["animate","--frames","3","-o","ok.png/f%d.png"], "ok.png is not a folder"),
 # scene files
 ("scene: missing file", ["render","--scene","missing.json","-o","out.png"], "missing.json"),
 ("scene: bad colour", ["render","--scene","scene-bad-colour.json","-o","out.png"], "image.background"),
 ("scene: unknown key", ["render","--scene","scene-unknown-key.json","-o","out.png"], "camera.veiw"),
 ("scene: not JSON", ["render","--scene","scene-not-json.json","-o","out.png"], "line 1"),
 ("scene: not an object", ["render","--scene","scene-array.json","-o","out.png"], "scene-array.json"),
 ("render: a margin round a PNG", ["render","--margin","4pt","-o","out.png"], "--margin: is the margin round a cropped PDF or SVG page"),
 ("render: margin without a unit", ["render","--margin","5","-o","out.pdf"], "--margin: 5"),
 ("render: overlay over a PDF", ["render","-o","out.pdf","--overlay","out.tikz"], "--overlay: puts TeX labels over a PNG"),
 ("render: overlay not a .tikz", ["render","-o","out.png","--overlay","out.tex"], "--overlay: out.tex: the name must end in .tikz"),
 ("render: overlay onto the manifest", ["render","-o","out.png","--manifest","out.tikz","--overlay","out.tikz"], "--overlay"),
 ("scene: label markup unknown command", ["render","--scene","scene-label-unknown-command.json","-o","out.pdf"], "objects[0].label: unknown command \\frac"),
 ("scene: title with an open brace", ["render","--scene","scene-title-open-brace.json","-o","out.png"], "title: a { without its }"),
 ("scene: nested too deep", ["render","--scene","scene-deep.json","-o","out.png"], "nested more than 32"),
 ("scene: zero axis", ["render","--scene","scene-bad-rotation.json","-o","out.png"], "rotation[0].axis"),
 ("scene: broken mesh", ["render","--scene","scene-bad-mesh.json","-o","out.png"], "garbage.ply"),
 ("scene: zero frames", ["animate","--scene","scene-zero-frames.json","-o","f%d.png"], "animation.frames"),
 ("scene: binary garbage", ["render","--scene","scene-binary.json","-o","out.png"], "scene-binary.json"),
 ("scene: a folder", ["render","--scene","a-folder","-o","out.png"], "a-folder"),
 ("render: unknown theme", ["render","--theme","neon","-o","out.png"], "--theme"),
 ("render: unknown mesh fit", ["render","--mesh-fit","squash","-o","out.png"], "--mesh-fit: expected uniform, stretch or none, got \"squash\""),
 ("render: unknown mesh up axis", ["render","--mesh-up","w","-o","out.png"], "--mesh-up: expected x, y or z, got \"w\""),
 ("render: mesh scale zero", ["render","--mesh-scale","0","-o","out.png"], "--mesh-scale"),
 ("render: unknown steps mode", ["render","--steps","all","--rotation","axis=1,0,0;angle=90","--rotation","axis=0,0,1;angle=90","-o","out.png"], "--steps: expected auto, factors, net or both, got \"all\""),
 # batch
 ("batch: missing list", ["batch","missing.jsonl"], "missing.jsonl"),
 ("batch: empty folder", ["batch","a-folder"], "a-folder"),
 ("batch: out-dir is a file", ["batch","--out-dir","ok.png","a-folder"], "--out-dir: ok.png"),
 # diff and PNGs
 ("diff: missing file", ["diff","missing.png","ok.png"], "missing.png"),
 # terminal escapes from input are shown escaped, never sent raw; the test also
 # checks that no case's message holds a raw control character
 ("security: newline in a file name", ["render","--scene","fake\nrotviz: equal.json"], "fake\\nrotviz: equal.json"),
 ("security: escape in a spec key", ["solve","--rotation","axis=0,0,1;angle=30;\x1b[31mbogus=1"], "\\e[31mbogus"),
 ("security: escape in a scene key", ["render","--scene","scene-escape-key.json"], "\\e[2Jcamera"),
 ("security: bell in an unknown command", ["\x07spin"], "\\aspin"),
 # scenes from elsewhere read nothing outside where they are confined, and no message quotes a
 # file that is not JSON or more than 20 characters of a value
 ("security: confined scene names a mesh outside", ["render","--scene","scene-mesh-outside.json","--confine",".","-o","out.png"], "outside the folder ."),
 ("security: a file that is not JSON is not quoted", ["render","--scene","secret.json","-o","out.png"], "not valid JSON"),
 ("security: assimp quotes nothing of the file", ["render","--mesh","secret.q3o","-o","out.png"], "secret.q3o: cannot load mesh"),
 ("security: a long value is quoted in part", ["render","--scene","scene-long-value.json","-o","out.png"], "(28 characters)"),
 # an output never overwrites an input, checked before anything renders
 ("diff: diff image over the golden", ["diff","ok.png","ok-other.png","--diff-out","ok.png"], "--diff-out: ok.png is ok.png, an input"),
 ("diff: diff image over the other input", ["diff","ok.png","ok-other.png","--diff-out","./ok-other.png"], "an input of the comparison"),
 ("render: manifest over the image", ["render","-o","fig.png","--manifest","fig.png"], "--manifest: fig.png is the file of -o"),
 ("animate: manifest over a frame", ["animate","--frames","3","-o","f%d.png","--manifest","./f1.png"], "--manifest: ./f1.png is frame 1 of -o"),
 ("animate: manifest over the scene", ["animate","--frames","3","-o","f%d.png","--scene","scene-ok.json","--manifest","scene-ok.json"], "--manifest: scene-ok.json is the file of --scene"),
 ("render: manifest over the scene", ["render","--scene","scene-ok.json","-o","x.png","--manifest","scene-ok.json"], "--manifest: scene-ok.json is the file of --scene"),
 # untrusted inputs: devices are refused before they are read
 ("diff: the zero device", ["diff","/dev/zero","ok.png"], "/dev/zero: not a regular file"),
 ("diff: a device as mask", ["diff","ok.png","ok.png","--mask","/dev/null"], "--mask: /dev/null: not a regular file"),
 ("diff: a PNG inflating past its header", ["diff","bomb.png","ok.png"], "inflates to more than"),
 ("diff: truncated PNG", ["diff","truncated.png","ok.png"], "truncated.png"),
 ("diff: wrong CRC", ["diff","bad-crc.png","ok.png"], "bad-crc.png"),
 ("diff: absurd dimensions", ["diff","huge-dimensions.png","ok.png"], "huge-dimensions.png"),
 ("diff: 0x0 PNG", ["diff","zero-size.png","ok.png"], "zero-size.png"),
 ("diff: text file named .png", ["diff","not-a-png.png","ok.png"], "not-a-png.png"),
 ("diff: empty file", ["diff","ok.png","empty.png"], "empty.png"),
 ("diff: threshold beyond 1", ["diff","--threshold","2","ok.png","ok-other.png"], "--threshold"),
 ("diff: mask missing", ["diff","--mask","missing.png","ok.png","ok-other.png"], "missing.png"),
 ("diff: mask of another size", ["diff","--mask","small-mask.png","ok.png","ok-other.png"], "--mask: small-mask.png is 4x3, the images are 8x6"),
 ("diff: ignore with three numbers", ["diff","--ignore","1,2,3","ok.png","ok-other.png"], "--ignore"),
 ("diff: folder against file", ["diff","a-folder","ok.png"], "a-folder"),
 ("diff: diff image folder is a file", ["diff","--diff-out","ok.png/d.png","ok.png","ok-other.png"], "ok.png"),
]
out = [{"name": n, "args": a, "mention": m} for n, a, m in cases]
# What no message may hold: the secret's parts.
for c in out:
    if c["name"].startswith("security: ") and ("secret" in " ".join(c["args"]) or "long-value" in " ".join(c["args"])):
        c["absent"] = ["root", "sk-FAKE-0123", "0123456789", "bash"]
out.append({"name": "render: GALLIUM_DRIVER names a driver OSMesa lacks", "env": {"GALLIUM_DRIVER": "zink"},
            "args": ["render", "-o", "out.png"], "mention": "GALLIUM_DRIVER=zink"})
out.append({"name": "animate: GALLIUM_DRIVER misspelt", "env": {"GALLIUM_DRIVER": "llvmpip"},
            "args": ["animate", "--frames", "3", "-o", "f%d.png"], "mention": "GALLIUM_DRIVER=llvmpip"})
# Mesa's debugging overrides that take from what rotviz needs crash Mesa: refused first, and
# the value is quoted in part
out.append({"name": "render: MESA_EXTENSION_OVERRIDE removes an extension", "env": {"MESA_EXTENSION_OVERRIDE": "-GL_ARB_uniform_buffer_object"},
            "args": ["render", "-o", "out.png"], "mention": "MESA_EXTENSION_OVERRIDE"})
out.append({"name": "render: MESA_GLSL_VERSION_OVERRIDE below 330", "env": {"MESA_GLSL_VERSION_OVERRIDE": "110"},
            "args": ["render", "-o", "out.png"], "mention": "MESA_GLSL_VERSION_OVERRIDE=110"})
out.append({"name": "security: a long GALLIUM_DRIVER is quoted in part", "env": {"GALLIUM_DRIVER": "zink" + "-secret-0123456789" * 5},
            "args": ["render", "-o", "out.png"], "mention": "GALLIUM_DRIVER=zink", "absent": ["0123456789"]})
# Backends: a bad name in the flag or the variable, a device EGL does not have, and
# drivers Mesa's EGL cannot load (Mesa unloads that driver on the failure, so the sanitizer
# builds run these without leak checks: mesa_unloads_its_driver).
out.append({"name": "render: --backend names no backend",
            "args": ["render", "--backend", "vulkan", "-o", "out.png"], "mention": "--backend: vulkan"})
out.append({"name": "batch: ROTVIZ_BACKEND names no backend", "env": {"ROTVIZ_BACKEND": "gpu"},
            "args": ["batch", "missing.jsonl"], "mention": "ROTVIZ_BACKEND=gpu"})
out.append({"name": "render: ROTVIZ_EGL_DEVICE is not a device", "env": {"ROTVIZ_EGL_DEVICE": "99"},
            "args": ["render", "--backend", "egl", "-o", "out.png"], "mention": "ROTVIZ_EGL_DEVICE=99"})
out.append({"name": "render on EGL: GALLIUM_DRIVER names a driver there is none for", "env": {"GALLIUM_DRIVER": "zink"},
            "args": ["render", "--backend", "egl", "-o", "out.png"], "mention": "GALLIUM_DRIVER=zink",
            "mesa_unloads_its_driver": True})
out.append({"name": "animate on EGL: GALLIUM_DRIVER misspelt", "env": {"GALLIUM_DRIVER": "llvmpip"},
            "args": ["animate", "--backend", "egl", "--frames", "3", "-o", "f%d.png"], "mention": "GALLIUM_DRIVER=llvmpip",
            "mesa_unloads_its_driver": True})
out.append({"name": "security: a long GALLIUM_DRIVER on EGL is quoted in part", "env": {"GALLIUM_DRIVER": "zink" + "-secret-0123456789" * 5},
            "args": ["render", "--backend", "egl", "-o", "out.png"], "mention": "GALLIUM_DRIVER=zink", "absent": ["0123456789"],
            "mesa_unloads_its_driver": True})
# Vector output: the same checks before anything is drawn, and nothing half-written.
out.append({"name": "render: PDF into a folder that is a file", "args": ["render", "-o", "ok.png/fig.pdf"], "mention": "ok.png is not a folder"})
out.append({"name": "render: SVG with a broken scene", "args": ["render", "--scene", "scene-bad-rotation.json", "-o", "fig.svg"],
            "mention": "scene-bad-rotation.json"})
out.append({"name": "render: PDF manifest over the PDF", "args": ["render", "-o", "fig.pdf", "--manifest", "fig.pdf"],
            "mention": "--manifest: fig.pdf is the file of -o"})
out.append({"name": "render: --latex with a PNG", "args": ["render", "--latex", "-o", "fig.png"],
            "mention": "--latex"})
print(len(out))
import os
json.dump(out, open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "cases.json"), "w"), indent=1)
