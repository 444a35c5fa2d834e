// rotviz's figure viewer: draws the page's data (the draw lists of the still and of the motion's
// frames, written by page_data.cpp) with three.js, in the passes and the lighting of rotviz's
// PNG (docs/architecture.md), and places the labels, typeset by KaTeX, where the layout put them.
// Drag turns the figure about its centre, the wheel zooms, the start-view button goes back; with a
// motion, the slider and the play button show `rotviz animate`'s frames. The URL's fragment may
// ask for a moment (#t=0.5) or for the motion to play (#play, unless the reader prefers reduced
// motion). What it drew is written as data attributes, which the tests read back.
(function () {
  'use strict';
  const root = document.getElementById('rotviz');
  const errors = [];
  const fail = (message) => {
    errors.push(String(message));
    root.dataset.errors = String(errors.length);
    root.dataset.error = errors[0];
  };
  window.addEventListener('error', (event) => fail(event.message));
  window.addEventListener('unhandledrejection', (event) => fail(event.reason));

  // The libraries travel gzip-compressed in base64 (the page stays small); the browser inflates
  // them.
  const bytesOf = (text) => {
    const s = atob(text);
    const bytes = new Uint8Array(s.length);
    for (let i = 0; i < s.length; ++i) {
      bytes[i] = s.charCodeAt(i);
    }
    return bytes;
  };
  const inflate = async (id) => {
    const packed = bytesOf(document.getElementById(id).textContent.trim());
    const stream = new Blob([packed]).stream().pipeThrough(new DecompressionStream('gzip'));
    return new Response(stream).text();
  };
  const runScript = (text) => {
    const script = document.createElement('script');
    script.textContent = text;
    document.head.appendChild(script);
  };
  const f32 = (text) => new Float32Array(bytesOf(text).buffer);
  const u32 = (text) => new Uint32Array(bytesOf(text).buffer);

  const MESH_VERTEX = `
precision highp float;
attribute vec3 position;
attribute vec3 normal;
uniform mat4 uModelView;
uniform mat4 projectionMatrix;
uniform mat3 uNormalMatrix;
varying vec3 vPosition;
varying vec3 vNormal;
void main() {
  vec4 p = uModelView * vec4(position, 1.0);
  vPosition = p.xyz;
  vNormal = uNormalMatrix * normal;
  gl_Position = projectionMatrix * p;
}`;
  // shaders/mesh.frag's lighting: Blinn-Phong with a key and a fill light fixed to the camera.
  const MESH_FRAGMENT = `
precision highp float;
varying vec3 vPosition;
varying vec3 vNormal;
uniform vec4 uColor;
uniform float uSpecular;
void main() {
  vec3 kKey = normalize(vec3(-0.3, 0.4, 0.9));
  vec3 kFill = normalize(vec3(0.6, -0.55, 0.6));
  vec3 toEye = normalize(-vPosition);
  vec3 n = normalize(vNormal);
  if (dot(n, toEye) < 0.0) {
    n = -n;
  }
  float diffuse = 0.32 * max(dot(n, kKey), 0.0) + 0.14 * max(dot(n, kFill), 0.0);
  float specular = uSpecular * pow(max(dot(n, normalize(kKey + toEye)), 0.0), 48.0);
  vec3 rgb = min(uColor.rgb * (0.60 + diffuse) + vec3(specular), vec3(1.0));
  gl_FragColor = vec4(rgb * uColor.a, uColor.a);
}`;
  // shaders/edge.geom's quads, made in the vertex shader: each edge is four vertices that carry
  // both ends and which corner they are.
  const EDGE_VERTEX = `
precision highp float;
attribute vec3 position;
attribute vec3 other;
attribute vec2 corner;
uniform mat4 uModelView;
uniform mat4 projectionMatrix;
uniform vec2 uViewportPx;
uniform float uWidthPx;
void main() {
  vec4 a = projectionMatrix * uModelView * vec4(position, 1.0);
  vec4 b = projectionMatrix * uModelView * vec4(other, 1.0);
  vec2 sa = a.xy / a.w * uViewportPx * 0.5;
  vec2 sb = b.xy / b.w * uViewportPx * 0.5;
  vec2 direction = sb - sa;
  float len = length(direction);
  if (a.w <= 0.0 || b.w <= 0.0 || len < 1e-6) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    return;
  }
  direction /= len;
  vec2 normal = vec2(-direction.y, direction.x) * (0.5 * uWidthPx) * corner.y;
  vec2 along = direction * (0.5 * uWidthPx);
  vec2 s = corner.x < 0.5 ? sa - along : sb + along;
  vec4 c = corner.x < 0.5 ? a : b;
  gl_Position = vec4((s + normal) * (2.0 / uViewportPx) * c.w, c.z, c.w);
}`;
  const EDGE_FRAGMENT = `
precision highp float;
uniform vec4 uColor;
void main() {
  gl_FragColor = vec4(uColor.rgb * uColor.a, uColor.a);
}`;

  // draw_list.hpp's constants.
  const HIDDEN_ALPHA = 0.28;
  const EMPHASISED_ALPHA = 0.9;
  const OVER_FILM_ALPHA = 0.9;
  const EMPHASISED_OVER_FILM_ALPHA = 1.0;
  const CASING_OFFSET = 1.0;
  const DISC_OFFSET_STEP = 2.0;
  const OUTLINE = 1;
  const XRAY = 2;
  const CASING = 4;
  const EMPHASISED = 8;
  const DISC = 16;

  function start(THREE, katex, data) {
    const width = data.width;
    const height = data.height;
    const figure = root.querySelector('.rotviz-figure');
    const canvas = figure.querySelector('canvas');
    const labelLayer = figure.querySelector('.rotviz-labels');
    figure.style.width = width + 'px';
    figure.style.height = height + 'px';
    const renderer = new THREE.WebGLRenderer({
      canvas: canvas, antialias: true, alpha: true, premultipliedAlpha: true,
      preserveDrawingBuffer: true});
    const ratio = window.devicePixelRatio || 1;
    renderer.setPixelRatio(ratio);
    renderer.setSize(width, height);
    renderer.autoClear = false;
    renderer.sortObjects = false;
    const bg = data.background;
    renderer.setClearColor(new THREE.Color(bg[0], bg[1], bg[2]), bg[3]);

    // The geometries, made once.
    const geometries = data.geometries.map((g) => {
      const surface = new THREE.BufferGeometry();
      surface.setAttribute('position', new THREE.BufferAttribute(f32(g.p), 3));
      surface.setAttribute('normal', new THREE.BufferAttribute(f32(g.n), 3));
      surface.setIndex(new THREE.BufferAttribute(u32(g.i), 1));
      return {surface: surface, edges: edgeGeometry(THREE, f32(g.p), u32(g.e))};
    });
    const tubes = data.paths.map((p) => f32(p));
    const tubeGeometries = new Map();
    const tubeOf = (path, radius) => {
      const key = path + ':' + radius;
      if (!tubeGeometries.has(key)) {
        tubeGeometries.set(key, tubeGeometry(THREE, tubes[path], radius, data.tubeSegments));
      }
      return tubeGeometries.get(key);
    };

    // Each item of the data as three.js can draw it: its geometry, pose, and the model-view and
    // normal matrices its materials share, set at each draw. The pose is not three.js's own
    // object matrix: three.js inverts that for a normal matrix and warns where it is singular (a
    // mirror's motion flattens the body half-way); the normal matrix here is the cofactor
    // matrix, which a flat pose has too.
    const identity = new THREE.Matrix4();
    const items = data.items.map((item) => {
      const model = item.m ? new THREE.Matrix4().fromArray(item.m) : identity;
      const geometry = item.g !== undefined ? geometries[item.g] :
        {surface: tubeOf(item.path, item.r), edges: null};
      return {
        data: item, model: model, geometry: geometry,
        modelView: {value: new THREE.Matrix4()},
        normal: {value: new THREE.Matrix3()},
        translucent: item.c[3] < 1.0,
      };
    });

    const materials = new Map();
    const meshMaterial = (key, item, color, specular, options) => {
      const material = new THREE.RawShaderMaterial({
        vertexShader: MESH_VERTEX, fragmentShader: MESH_FRAGMENT,
        uniforms: {
          uColor: {value: new THREE.Vector4(color[0], color[1], color[2], color[3])},
          uSpecular: {value: specular}, uModelView: item.modelView, uNormalMatrix: item.normal},
      });
      configure(THREE, material, options);
      materials.set(key, material);
      return material;
    };
    const edgeUniforms = {uViewportPx: {value: new THREE.Vector2(width * ratio, height * ratio)},
      uWidthPx: {value: data.outlinePx * ratio}};
    const edgeMaterial = (item, color, options) => {
      const material = new THREE.RawShaderMaterial({
        vertexShader: EDGE_VERTEX, fragmentShader: EDGE_FRAGMENT,
        uniforms: {
          uColor: {value: new THREE.Vector4(color[0], color[1], color[2], color[3])},
          uModelView: item.modelView,
          uViewportPx: edgeUniforms.uViewportPx, uWidthPx: edgeUniforms.uWidthPx},
      });
      configure(THREE, material, options);
      return material;
    };
    const outlineInk = (item) => [0.12, 0.12, 0.14, item.data.c[3] < 1.0 ? 0.45 : 1.0];

    // The passes of a frame (frame_passes.cpp), each a scene of meshes drawn in order.
    const passCache = new Map();
    const passesOf = (frameKey, frame) => {
      if (passCache.has(frameKey)) {
        return passCache.get(frameKey);
      }
      const list = frame.items.map((i) => items[i]);
      const opaque = list.filter((item) => !item.translucent);
      const translucent = list.filter((item) => item.translucent);
      const meshOf = (item, geometry, material) => {
        const mesh = new THREE.Mesh(geometry, material);
        mesh.matrixAutoUpdate = false;
        mesh.frustumCulled = false;
        mesh.userData.item = item;
        return mesh;
      };
      const surface = (item, color, specular, options) =>
        meshOf(item, item.geometry.surface, meshMaterial(null, item, color, specular, options));
      const edges = (item) => item.geometry.edges && (item.data.f & OUTLINE) ?
        meshOf(item, item.geometry.edges, edgeMaterial(item, outlineInk(item), {
          depthFunc: THREE.LessEqualDepth, depthWrite: !item.translucent,
          blend: item.translucent})) : null;
      const scene = () => {
        const s = new THREE.Scene();
        s.autoUpdate = true;
        return s;
      };
      // Pass 1: opaque surfaces, casings as rims (their back faces), discs each a little nearer.
      const solid = scene();
      let discs = 0;
      for (const item of opaque) {
        const f = item.data.f;
        discs += f & DISC ? 1 : 0;
        const offset = f & CASING ? [-CASING_OFFSET, -CASING_OFFSET] :
          f & DISC ? [1.0, 1.0 - DISC_OFFSET_STEP * discs] : [1.0, 1.0];
        solid.add(surface(item, item.data.c, item.data.s, {
          side: f & CASING ? THREE.BackSide : THREE.DoubleSide, offset: offset,
          depthFunc: THREE.LessEqualDepth, depthWrite: true, blend: false}));
      }
      for (const item of opaque) {
        const e = edges(item);
        if (e) {
          solid.add(e);
        }
      }
      // Pass 2b: the hidden parts of vectors and arcs, faint; an emphasised vector's strong.
      const hidden = scene();
      const behind = {depthFunc: THREE.GreaterDepth, depthWrite: false, blend: true};
      for (const item of opaque) {
        if ((item.data.f & XRAY) && !(item.data.f & EMPHASISED)) {
          const c = item.data.c;
          hidden.add(surface(item, [c[0], c[1], c[2], HIDDEN_ALPHA], 0.0,
            Object.assign({side: THREE.DoubleSide}, behind)));
        }
      }
      for (const casing of [true, false]) {
        for (const item of opaque) {
          const f = item.data.f;
          if ((f & EMPHASISED) && Boolean(f & CASING) === casing) {
            const c = item.data.c;
            hidden.add(surface(item, [c[0], c[1], c[2], EMPHASISED_ALPHA], item.data.s,
              Object.assign({side: casing ? THREE.DoubleSide : THREE.FrontSide}, behind)));
          }
        }
      }
      // Pass 3: translucent surfaces back to front (ordered at each draw), each body's back
      // faces before its front faces, then their outlines.
      const films = translucent.map((item) => {
        const film = {depthFunc: THREE.LessEqualDepth, depthWrite: false, blend: true};
        return {item: item, meshes: [
          surface(item, item.data.c, item.data.s, Object.assign({side: THREE.BackSide}, film)),
          surface(item, item.data.c, item.data.s, Object.assign({side: THREE.FrontSide}, film))]};
      });
      const filmEdges = translucent.map(edges).filter((e) => e);
      // Pass 3b: vectors and arcs again over the films in front of them, casings first.
      const over = scene();
      for (const casing of [true, false]) {
        for (const item of opaque) {
          const f = item.data.f;
          if ((f & (XRAY | CASING)) && Boolean(f & CASING) === casing) {
            const c = item.data.c;
            const alpha = f & EMPHASISED ? EMPHASISED_OVER_FILM_ALPHA : OVER_FILM_ALPHA;
            const offset = casing ? -CASING_OFFSET : 1.0;
            over.add(surface(item, [c[0], c[1], c[2], alpha], item.data.s, {
              side: casing ? THREE.BackSide : THREE.FrontSide, offset: [offset, offset],
              depthFunc: THREE.LessEqualDepth, depthWrite: false, blend: true}));
          }
        }
      }
      const passes = {list: list, solid: solid, hidden: hidden, films: films,
        filmEdges: filmEdges, over: over, filmScene: scene()};
      passCache.set(frameKey, passes);
      return passes;
    };

    // The view: the start view turned about the figure's centre and zoomed.
    const centre = new THREE.Vector3().fromArray(data.centre);
    const state = {azimuth: 0.0, elevation: 0.0, zoom: 1.0, frame: null, t: null};
    const camera = new THREE.Camera();
    camera.matrixAutoUpdate = false;
    const viewOf = (base) => {
      const view = new THREE.Matrix4().fromArray(base);
      const right = new THREE.Vector3(view.elements[0], view.elements[4], view.elements[8]);
      const turn = new THREE.Matrix4().makeRotationAxis(right.normalize(), state.elevation)
        .multiply(new THREE.Matrix4().makeRotationZ(state.azimuth));
      return view.multiply(new THREE.Matrix4().makeTranslation(centre.x, centre.y, centre.z))
        .multiply(turn)
        .multiply(new THREE.Matrix4().makeTranslation(-centre.x, -centre.y, -centre.z));
    };
    const current = () => state.frame === null ?
      {key: 'still', frame: data.still.frame, view: data.still.view,
        projection: data.still.projection} :
      {key: state.frame, frame: data.motion.frames[state.frame], view: data.motion.view,
        projection: data.motion.projection};

    const cofactor = (m, out) => {
      const e = m.elements;  // column-major
      const c0 = new THREE.Vector3(e[0], e[1], e[2]);
      const c1 = new THREE.Vector3(e[4], e[5], e[6]);
      const c2 = new THREE.Vector3(e[8], e[9], e[10]);
      const a = new THREE.Vector3().crossVectors(c1, c2);
      const b = new THREE.Vector3().crossVectors(c2, c0);
      const c = new THREE.Vector3().crossVectors(c0, c1);
      out.set(a.x, b.x, c.x, a.y, b.y, c.y, a.z, b.z, c.z);
    };

    let pending = false;
    const draw = () => {
      pending = false;
      const shown = current();
      const view = viewOf(shown.view);
      const projection = new THREE.Matrix4().fromArray(shown.projection);
      projection.premultiply(new THREE.Matrix4().makeScale(state.zoom, state.zoom, 1.0));
      camera.matrix.getInverse(view);
      camera.matrixWorldNeedsUpdate = true;
      camera.projectionMatrix.copy(projection);
      camera.projectionMatrixInverse.getInverse(projection);
      const passes = passesOf(shown.key, shown.frame);
      for (const item of passes.list) {
        item.modelView.value.multiplyMatrices(view, item.model);
        cofactor(item.modelView.value, item.normal.value);
      }
      const depthOf = (item) => {
        const origin = new THREE.Vector3().setFromMatrixPosition(item.model).applyMatrix4(view);
        return -origin.z;
      };
      const films = passes.films.slice().sort((a, b) => depthOf(b.item) - depthOf(a.item));
      passes.filmScene.children.length = 0;
      for (const film of films) {
        for (const mesh of film.meshes) {
          passes.filmScene.add(mesh);
        }
      }
      for (const edge of passes.filmEdges) {
        passes.filmScene.add(edge);
      }
      renderer.clear(true, true, true);
      for (const scene of [passes.solid, passes.hidden, passes.filmScene, passes.over]) {
        renderer.render(scene, camera);
      }
      placeLabels(shown.frame, shown, view, projection);
      root.dataset.frame = state.frame === null ? 'still' : String(state.frame);
      root.dataset.t = state.t === null ? '' : String(state.t);
      root.dataset.drawn = String(Number(root.dataset.drawn || 0) + 1);
      root.dataset.requests = String(performance.getEntriesByType('resource').length);
    };
    const redraw = () => {
      if (!pending) {
        pending = true;
        requestAnimationFrame(draw);
      }
    };

    // The labels: HTML over the canvas, typeset by KaTeX (their text where KaTeX refuses the
    // TeX), each kept at its place beside its anchor as the anchor moves.
    const labelElements = new Map();
    const pixelOf = (world, view, projection) => {
      const p = new THREE.Vector3().fromArray(world).applyMatrix4(view).applyMatrix4(projection);
      return [(p.x + 1.0) / 2.0 * width, (1.0 - p.y) / 2.0 * height];
    };
    const css = (c) => 'rgba(' + Math.round(c[0] * 255) + ',' + Math.round(c[1] * 255) + ',' +
      Math.round(c[2] * 255) + ',' + c[3] + ')';
    const haloPx = Math.max(1.0, 1.8 * height / 1200.0);
    const typeset = (element, tex, text, color) => {
      try {
        katex.render(tex, element, {throwOnError: true, trust: false, strict: 'ignore',
          output: 'html', displayMode: false});
        element.dataset.typeset = 'katex';
      } catch (error) {
        element.textContent = text;
        element.dataset.typeset = 'text';
      }
      element.style.color = css(color);
    };
    const labelElement = (label) => {
      const key = label.name + '\u0000' + label.tex + '\u0000' + label.box.join(',');
      if (labelElements.has(key)) {
        return labelElements.get(key);
      }
      const element = document.createElement('div');
      element.className = 'rotviz-label';
      element.dataset.name = label.name;
      const ink = document.createElement('span');
      ink.className = 'rotviz-ink';
      element.appendChild(ink);
      typeset(ink, label.tex, label.text, label.color);
      if (label.halo[3] > 0.0) {
        const h = haloPx;
        const shadows = [];
        for (let k = 0; k < 8; ++k) {
          const a = k * Math.PI / 4.0;
          shadows.push((h * Math.cos(a)).toFixed(2) + 'px ' + (h * Math.sin(a)).toFixed(2) +
            'px 0 ' + css(label.halo));
        }
        ink.style.textShadow = shadows.join(',');
      }
      element.style.width = label.box[2] + 'px';
      element.style.height = label.box[3] + 'px';
      labelLayer.appendChild(element);
      // The typeset label as high as the layout's box, narrower where it would be wider.
      ink.style.fontSize = (label.box[3] / 1.45) + 'px';
      const fit = () => {
        const r = ink.getBoundingClientRect();
        if (r.height > 0) {
          let size = parseFloat(ink.style.fontSize) * label.box[3] / r.height;
          const w = r.width * label.box[3] / r.height;
          if (w > label.box[2] + 2.0) {
            size *= (label.box[2] + 2.0) / w;
          }
          ink.style.fontSize = size + 'px';
        }
      };
      fit();
      fit();
      labelElements.set(key, element);
      return element;
    };
    const placeLabels = (frame, shown, view, projection) => {
      for (const element of labelElements.values()) {
        element.style.display = 'none';
      }
      const origin = figure.getBoundingClientRect();
      for (const label of frame.labels) {
        if (!label.drawn) {
          continue;
        }
        const element = labelElement(label);
        const now = pixelOf(label.anchor, view, projection);
        const x = label.box[0] + now[0] - label.pixel[0];
        const y = label.box[1] + now[1] - label.pixel[1];
        element.style.display = '';
        element.style.left = x + 'px';
        element.style.top = y + 'px';
        const box = element.getBoundingClientRect();
        const ink = element.firstChild.getBoundingClientRect();
        const rect = (r) => [r.left - origin.left, r.top - origin.top, r.width, r.height]
          .map((v) => v.toFixed(2)).join(',');
        element.dataset.box = rect(box);
        element.dataset.ink = rect(ink);
      }
    };

    // Turning and zooming.
    let drag = null;
    canvas.addEventListener('pointerdown', (event) => {
      drag = {x: event.clientX, y: event.clientY};
      try {
        canvas.setPointerCapture(event.pointerId);  // the drag goes on outside the canvas
      } catch (error) {
        // a pointer the browser does not track (a synthetic event): turned all the same
      }
    });
    canvas.addEventListener('pointermove', (event) => {
      if (drag) {
        state.azimuth += (event.clientX - drag.x) * 0.01;
        state.elevation += (event.clientY - drag.y) * 0.01;
        drag = {x: event.clientX, y: event.clientY};
        redraw();
      }
    });
    const release = () => {
      drag = null;
    };
    canvas.addEventListener('pointerup', release);
    canvas.addEventListener('pointercancel', release);
    canvas.addEventListener('wheel', (event) => {
      event.preventDefault();
      state.zoom = Math.min(8.0, Math.max(0.25, state.zoom * Math.exp(-event.deltaY * 0.001)));
      redraw();
    }, {passive: false});

    // The controls, under the figure.
    const controls = root.querySelector('.rotviz-controls');
    const button = (text, title, action) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = text;
      b.title = title;
      b.addEventListener('click', action);
      controls.appendChild(b);
      return b;
    };
    let playing = null;
    const stop = () => {
      if (playing !== null) {
        cancelAnimationFrame(playing);
        playing = null;
      }
    };
    button('\u21ba', 'Back to the start view', () => {
      stop();
      state.azimuth = 0.0;
      state.elevation = 0.0;
      state.zoom = 1.0;
      state.frame = null;
      state.t = null;
      if (slider) {
        slider.value = '1';
      }
      redraw();
    });
    let slider = null;
    let readout = null;
    const showT = (t) => {
      const n = data.motion.frames.length;
      const k = Math.max(0, Math.min(n - 1, Math.round(t * (n - 1))));
      state.frame = k;
      state.t = k / (n - 1);
      slider.value = String(state.t);
      readout.textContent = 't = ' + state.t.toFixed(2);
      redraw();
    };
    const play = () => {
      stop();
      const played = data.motion.played;
      const began = performance.now();
      const step = (now) => {
        const index = Math.floor((now - began) / 1000.0 * data.motion.fps);
        showT(played[Math.min(index, played.length - 1)]);
        playing = index < played.length - 1 ? requestAnimationFrame(step) : null;
      };
      playing = requestAnimationFrame(step);
    };
    if (data.motion) {
      button('\u25b6', 'Play the rotation', play);
      slider = document.createElement('input');
      slider.type = 'range';
      slider.min = '0';
      slider.max = '1';
      slider.step = String(1.0 / (data.motion.frames.length - 1));
      slider.value = '1';
      slider.setAttribute('aria-label', 't, from the identity (0) to the rotation (1)');
      slider.addEventListener('input', () => {
        stop();
        showT(Number(slider.value));
      });
      controls.appendChild(slider);
      readout = document.createElement('output');
      readout.textContent = 't = 1';
      controls.appendChild(readout);
    }

    // The figure's background under its title and controls too (and under the whole page where
    // the page is the figure's own), with the browser's dark controls on a dark one; a
    // transparent figure lets the page it is laid on show through.
    if (bg[3] > 0.0) {
      root.style.background = css(bg);
      if (document.body.classList.contains('rotviz-page')) {
        document.body.style.background = css(bg);
      }
      const luma = 0.2126 * bg[0] + 0.7152 * bg[1] + 0.0722 * bg[2];
      if (luma < 0.5) {
        root.style.colorScheme = 'dark';
        root.style.color = '#e8eaed';
      }
    }

    // The title, over the figure.
    if (data.title) {
      const title = root.querySelector('.rotviz-title');
      title.style.fontSize = data.title.px + 'px';
      title.style.height = data.title.band + 'px';
      title.style.lineHeight = data.title.band + 'px';
      title.style.width = width + 'px';
      typeset(title, data.title.tex, data.title.text, data.title.color);
    }

    const fragment = new URLSearchParams(window.location.hash.slice(1));
    if (fragment.has('view')) {  // #view=30,10: turned by 30° about z and 10° up from the start
      const turn = fragment.get('view').split(',').map(Number);
      state.azimuth = (turn[0] || 0) * Math.PI / 180.0;
      state.elevation = (turn[1] || 0) * Math.PI / 180.0;
    }
    if (data.motion && fragment.has('t')) {
      showT(Number(fragment.get('t')));
    }
    const reduced = window.matchMedia && window.matchMedia('(prefers-reduced-motion: reduce)').matches;
    if (data.motion && fragment.has('play') && !reduced) {
      play();
    }
    redraw();
  }

  // An edge list as quads: four vertices an edge, each with both ends and its corner.
  function edgeGeometry(THREE, positions, edges) {
    if (edges.length === 0) {
      return null;
    }
    const count = edges.length / 2;
    const here = new Float32Array(count * 12);
    const there = new Float32Array(count * 12);
    const corner = new Float32Array(count * 8);
    const index = new Uint32Array(count * 6);
    for (let e = 0; e < count; ++e) {
      const a = edges[2 * e];
      const b = edges[2 * e + 1];
      for (let v = 0; v < 4; ++v) {
        for (let c = 0; c < 3; ++c) {
          here[(4 * e + v) * 3 + c] = positions[3 * a + c];
          there[(4 * e + v) * 3 + c] = positions[3 * b + c];
        }
        corner[(4 * e + v) * 2] = v < 2 ? 0.0 : 1.0;
        corner[(4 * e + v) * 2 + 1] = v % 2 === 0 ? 1.0 : -1.0;
      }
      index.set([4 * e, 4 * e + 1, 4 * e + 2, 4 * e + 1, 4 * e + 3, 4 * e + 2], 6 * e);
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(here, 3));
    geometry.setAttribute('other', new THREE.BufferAttribute(there, 3));
    geometry.setAttribute('corner', new THREE.BufferAttribute(corner, 2));
    geometry.setIndex(new THREE.BufferAttribute(index, 1));
    return geometry;
  }

  // geometry.cpp's tube(): rings of `segments` round the path, carried along by
  // rotation-minimising frames.
  function tubeGeometry(THREE, path, radius, segments) {
    const n = path.length / 3;
    const at = (i) => new THREE.Vector3(path[3 * i], path[3 * i + 1], path[3 * i + 2]);
    const positions = [];
    const normals = [];
    const indices = [];
    let tangent = at(1).sub(at(0)).normalize();
    const t = [Math.abs(tangent.x), Math.abs(tangent.y), Math.abs(tangent.z)];
    const k = t[0] <= t[1] && t[0] <= t[2] ? 0 : t[1] <= t[2] ? 1 : 2;
    const unit = new THREE.Vector3(k === 0 ? 1 : 0, k === 1 ? 1 : 0, k === 2 ? 1 : 0);
    let normal = new THREE.Vector3().crossVectors(tangent, unit).normalize();
    for (let i = 0; i < n; ++i) {
      const next = at(i + 1 < n ? i + 1 : i);
      const previous = at(i > 0 ? i - 1 : i);
      const direction = next.sub(previous);
      if (direction.length() > 0.0) {
        tangent = direction.normalize();
      }
      normal = normal.sub(tangent.clone().multiplyScalar(normal.dot(tangent))).normalize();
      const binormal = new THREE.Vector3().crossVectors(tangent, normal);
      const centre = at(i);
      for (let s = 0; s <= segments; ++s) {
        const a = 2.0 * Math.PI * s / segments;
        const radial = normal.clone().multiplyScalar(Math.cos(a))
          .add(binormal.clone().multiplyScalar(Math.sin(a)));
        positions.push(centre.x + radius * radial.x, centre.y + radius * radial.y,
          centre.z + radius * radial.z);
        normals.push(radial.x, radial.y, radial.z);
      }
    }
    const stride = segments + 1;
    for (let i = 0; i + 1 < n; ++i) {
      for (let s = 0; s < segments; ++s) {
        const v = i * stride + s;
        indices.push(v, v + 1, v + stride, v + 1, v + stride + 1, v + stride);
      }
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(positions), 3));
    geometry.setAttribute('normal', new THREE.BufferAttribute(new Float32Array(normals), 3));
    geometry.setIndex(new THREE.BufferAttribute(new Uint32Array(indices), 1));
    return geometry;
  }

  // A material's state for its pass: faces, depth test and writes, polygon offset, and
  // premultiplied blending (the shaders write premultiplied colour).
  function configure(THREE, material, options) {
    material.side = options.side === undefined ? THREE.DoubleSide : options.side;
    material.depthTest = true;
    material.depthFunc = options.depthFunc;
    material.depthWrite = options.depthWrite;
    if (options.offset) {
      material.polygonOffset = true;
      material.polygonOffsetFactor = options.offset[0];
      material.polygonOffsetUnits = options.offset[1];
    }
    material.transparent = options.blend;
    if (options.blend) {
      material.blending = THREE.CustomBlending;
      material.blendEquation = THREE.AddEquation;
      material.blendSrc = THREE.OneFactor;
      material.blendDst = THREE.OneMinusSrcAlphaFactor;
      material.blendEquationAlpha = THREE.AddEquation;
      material.blendSrcAlpha = THREE.OneFactor;
      material.blendDstAlpha = THREE.OneMinusSrcAlphaFactor;
    } else {
      material.blending = THREE.NoBlending;
    }
  }

  (async () => {
    const data = JSON.parse(document.getElementById('rotviz-data').textContent);
    runScript(await inflate('rotviz-three'));
    runScript(await inflate('rotviz-katex'));
    if (document.fonts && document.fonts.ready) {
      await document.fonts.ready;
    }
    start(window.THREE, window.katex, data);
  })().catch(fail);
})();
