// privmap's viewer: draws window.PRIVMAP_VIEW (view_data.js, written by privmap) with three.js
// r111. The same page serves people (orbit controls, a time slider, play, path toggles) and the
// headless renderer (URL parameters, docs/viewer.md). Each frame drawn logs its size
// ("privmap-view: frame"), the screen position of every person and cone ("privmap-view: probe")
// and "privmap-view: ok", and sets the title, so a renderer knows the page works.
(function () {
  "use strict";
  var data = window.PRIVMAP_VIEW;
  if (!data || data.format !== "privmap-view") throw new Error("view_data.js: no privmap-view data");

  // --- settings from the URL ---------------------------------------------------------------
  var params = new URLSearchParams(window.location.search);
  function number(name, fallback) {
    var v = params.get(name);
    return v === null || v === "" || isNaN(Number(v)) ? fallback : Number(v);
  }
  var settings = {
    still: params.get("still") === "1",
    time: Math.min(1, Math.max(0, number("t", 0))),  // fraction of each path's duration
    snapshots: Math.max(0, Math.round(number("snapshots", 0))),
    side: params.get("layout") === "side",
    edges: params.get("edges") === "1",
    trace: params.get("trace") !== "0",
    view: params.get("view")                    // "x,y,z": direction from the target to the eye
  };
  var shown = data.paths.map(function (p, i) { return i; });
  if (params.get("paths") !== null && params.get("paths") !== "")
    shown = params.get("paths").split(",").map(Number).filter(function (i) {
      return i >= 0 && i < data.paths.length;
    });
  if (settings.still) document.body.classList.add("still");

  // privmap's frame is z-up.
  THREE.Object3D.DefaultUp.set(0, 0, 1);

  // --- colours ------------------------------------------------------------------------------
  function colourOf(rgb) { return new THREE.Color(rgb[0], rgb[1], rgb[2]); }
  var CONE = new THREE.Color(1.0, 0.31, 0.64);
  var UNSEEN_PERSON = new THREE.Color(0.78, 0.78, 0.78);
  var ROBOT = new THREE.Color(0.35, 0.37, 0.42);
  // Violation colours of traces and edges: blue (unseen) to red (seen).
  var CLEAR = new THREE.Color(0.15, 0.35, 0.95), VIOLATING = new THREE.Color(0.9, 0.05, 0.05);
  function violationColour(fraction) { return CLEAR.clone().lerp(VIOLATING, fraction); }

  // --- geometry helpers --------------------------------------------------------------------
  function indexedGeometry(positions, indices) {
    var g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.Float32BufferAttribute(positions, 3));
    g.setIndex(indices);
    g.computeVertexNormals();
    return g;
  }
  // The camera's spherical sector along +z: a cone from the apex closed by a spherical cap.
  function sectorGeometry(halfAngle, range) {
    var sides = 48, rings = 6, positions = [0, 0, 0], indices = [];
    for (var r = 0; r <= rings; r++) {
      var theta = halfAngle * (1 - r / rings);
      for (var c = 0; c < sides; c++) {
        var phi = 2 * Math.PI * c / sides;
        positions.push(range * Math.sin(theta) * Math.cos(phi), range * Math.sin(theta) * Math.sin(phi),
                       range * Math.cos(theta));
      }
    }
    for (r = 0; r < rings; r++)
      for (c = 0; c < sides; c++) {
        var a = 1 + r * sides + c, b = 1 + r * sides + (c + 1) % sides;
        indices.push(a, b + sides, a + sides, a, b, b + sides);  // outward, as the side's
      }
    for (c = 0; c < sides; c++) indices.push(0, 1 + (c + 1) % sides, 1 + c);
    return indexedGeometry(positions, indices);
  }
  // A tube of `sides` along a polyline, one colour per piece (vertex colours).
  function tubeGeometry(points, colours, radius) {
    var sides = 6, positions = [], colourArray = [], indices = [];
    var up = new THREE.Vector3(0, 0, 1), side = new THREE.Vector3(1, 0, 0);
    for (var i = 0; i + 1 < points.length; i++) {
      var p = points[i], q = points[i + 1], axis = q.clone().sub(p);
      if (axis.lengthSq() === 0) continue;
      axis.normalize();
      var u = Math.abs(axis.dot(up)) < 0.9 ? up.clone().cross(axis) : side.clone().cross(axis);
      u.normalize();
      var v = axis.clone().cross(u);
      var first = positions.length / 3;
      for (var end = 0; end < 2; end++)
        for (var s = 0; s < sides; s++) {
          var phi = 2 * Math.PI * s / sides, at = end ? q : p;
          var offset = u.clone().multiplyScalar(radius * Math.cos(phi)).add(v.clone().multiplyScalar(radius * Math.sin(phi)));
          positions.push(at.x + offset.x, at.y + offset.y, at.z + offset.z);
          colourArray.push(colours[i].r, colours[i].g, colours[i].b);
        }
      for (s = 0; s < sides; s++) {
        var n = (s + 1) % sides;
        indices.push(first + s, first + n, first + sides + n, first + s, first + sides + n, first + sides + s);
      }
    }
    var g = indexedGeometry(positions, indices);
    g.setAttribute("color", new THREE.Float32BufferAttribute(colourArray, 3));
    return g;
  }

  // --- the shared scene -------------------------------------------------------------------
  var scene = new THREE.Scene();
  scene.background = new THREE.Color(1, 1, 1);
  scene.add(new THREE.AmbientLight(0xffffff, 0.62));
  var sun = new THREE.DirectionalLight(0xffffff, 0.45);
  sun.position.set(0.4, -0.6, 1.0);
  scene.add(sun);

  var lo = new THREE.Vector3().fromArray(data.bounds[0]), hi = new THREE.Vector3().fromArray(data.bounds[1]);
  var centre = lo.clone().add(hi).multiplyScalar(0.5);
  var radius = Math.max(0.5, hi.clone().sub(lo).length() / 2);
  if (data.floor) {
    var size = Math.ceil(2 * radius + 2);
    var grid = new THREE.GridHelper(size, size, 0xc8c8c8, 0xe4e4e4);
    grid.rotation.x = Math.PI / 2;
    grid.position.set(Math.round(centre.x), Math.round(centre.y), 0);
    scene.add(grid);
  }
  var people = [];  // per person: {mesh, colour, probe}
  data.meshes.forEach(function (m) {
    var human = m.kind === "human";
    var material = new THREE.MeshLambertMaterial({color: human ? UNSEEN_PERSON : colourOf(m.colour), side: THREE.DoubleSide});
    var mesh = new THREE.Mesh(indexedGeometry(m.positions, m.indices), material);
    scene.add(mesh);
    if (human) {
      mesh.geometry.computeBoundingBox();
      var box = mesh.geometry.boundingBox, probe = new THREE.Vector3();
      box.getCenter(probe);
      probe.z = box.min.z + 0.45 * (box.max.z - box.min.z);  // the torso, below the head's sphere
      people[m.human] = {name: m.name, mesh: mesh, colour: colourOf(m.colour), probe: probe};
    }
  });
  var regions = data.regions.map(function (r) {
    var material = new THREE.MeshLambertMaterial({color: colourOf(r.colour), transparent: true, opacity: 0.16, depthWrite: false});
    var mesh = new THREE.Mesh(new THREE.SphereBufferGeometry(r.radius, 24, 16), material);
    mesh.position.fromArray(r.center);
    mesh.renderOrder = 1;
    scene.add(mesh);
    return {mesh: mesh, human: r.human};
  });
  var edgeLayer = null;
  if (data.edges) {
    var edgeColours = [];
    data.edges.violation_fraction.forEach(function (f) {
      var c = violationColour(f);
      edgeColours.push(c.r, c.g, c.b, c.r, c.g, c.b);
    });
    var eg = new THREE.BufferGeometry();
    eg.setAttribute("position", new THREE.Float32BufferAttribute(data.edges.lines, 3));
    eg.setAttribute("color", new THREE.Float32BufferAttribute(edgeColours, 3));
    edgeLayer = new THREE.LineSegments(eg, new THREE.LineBasicMaterial({vertexColors: THREE.VertexColors, transparent: true, opacity: 0.35}));
    edgeLayer.visible = settings.edges;
    scene.add(edgeLayer);
  }

  // --- paths: a robot, a cone, a trace and snapshots per path, each on its own layer --------
  var robot = data.robot, camera = robot.camera;
  var coneInLink = new THREE.Quaternion().fromArray(camera.rotation);
  var coneGeometry = sectorGeometry(camera.half_angle, camera.range);
  var sphereGeometry = new THREE.SphereBufferGeometry(1, 16, 12);
  var links = robot.links.length;

  function poseAt(path, time, link, position, rotation) {
    var t = path.times, k = 0;
    var lo = 0, hi = t.length - 1;
    while (lo < hi) { var mid = (lo + hi + 1) >> 1; if (t[mid] <= time) lo = mid; else hi = mid - 1; }
    k = Math.min(lo, t.length - 1);
    var k1 = Math.min(k + 1, t.length - 1);
    var f = k1 > k && t[k1] > t[k] ? (time - t[k]) / (t[k1] - t[k]) : 0;
    var a = path.poses, i = (k * links + link) * 7, j = (k1 * links + link) * 7;
    position.set(a[i], a[i + 1], a[i + 2]).lerp(new THREE.Vector3(a[j], a[j + 1], a[j + 2]), f);
    THREE.Quaternion.slerp(new THREE.Quaternion(a[i + 3], a[i + 4], a[i + 5], a[i + 6]),
                           new THREE.Quaternion(a[j + 3], a[j + 4], a[j + 5], a[j + 6]), rotation, f);
    return k;
  }
  function segmentAt(path, time) {
    var t = path.times, k = 0;
    while (k + 2 < t.length && t[k + 1] <= time) k++;
    return path.seen.length ? path.seen[Math.min(k, path.seen.length - 1)] : [];
  }
  function coneMesh(opacity, layer) {
    // Front faces only: one layer of pink over what the cone covers, so a person inside it
    // still shows their colour.
    var m = new THREE.Mesh(coneGeometry, new THREE.MeshBasicMaterial({color: CONE, transparent: true, opacity: opacity, depthWrite: false}));
    m.renderOrder = 2;
    m.layers.set(layer);
    scene.add(m);
    return m;
  }
  function placeCone(cone, path, time) {
    var p = new THREE.Vector3(), q = new THREE.Quaternion();
    poseAt(path, time, camera.link, p, q);
    cone.position.copy(p);
    cone.quaternion.copy(q.multiply(coneInLink));
  }

  var tracks = data.paths.map(function (path, index) {
    var layer = index + 1;
    var track = {path: path, layer: layer, spheres: [], cone: coneMesh(0.4, layer), snapshots: []};
    var material = new THREE.MeshLambertMaterial({color: ROBOT});
    robot.spheres.forEach(function (s) {
      var m = new THREE.Mesh(sphereGeometry, material);
      m.scale.setScalar(s[4]);
      m.layers.set(layer);
      scene.add(m);
      track.spheres.push({mesh: m, link: s[0], local: new THREE.Vector3(s[1], s[2], s[3])});
    });
    if (settings.trace && path.times.length > 1) {
      var points = [], colours = [];
      for (var k = 0; k < path.times.length; k++) {
        var i = (k * links + camera.link) * 7;
        points.push(new THREE.Vector3(path.poses[i], path.poses[i + 1], path.poses[i + 2]));
        if (k + 1 < path.times.length) colours.push(path.seen[k].length ? VIOLATING : CLEAR);
      }
      var trace = new THREE.Mesh(tubeGeometry(points, colours, 0.012 * Math.max(1, radius / 2)),
                                 new THREE.MeshBasicMaterial({vertexColors: THREE.VertexColors}));
      trace.layers.set(layer);
      scene.add(trace);
    }
    for (var s = 0; s < settings.snapshots; s++) {
      var time = settings.snapshots > 1 ? path.times[path.times.length - 1] * s / (settings.snapshots - 1) : 0;
      var ghost = coneMesh(0.22, layer);
      placeCone(ghost, path, time);
      track.snapshots.push({cone: ghost, time: time});
    }
    return track;
  });

  function placeRobot(track, time) {
    var p = new THREE.Vector3(), q = new THREE.Quaternion();
    var poses = [];
    for (var l = 0; l < links; l++) {
      poseAt(track.path, time, l, p, q);
      poses.push({p: p.clone(), q: q.clone()});
    }
    track.spheres.forEach(function (s) {
      var pose = poses[s.link];
      s.mesh.position.copy(s.local.clone().applyQuaternion(pose.q).add(pose.p));
    });
    placeCone(track.cone, track.path, time);
  }

  // Who the camera sees at the current time (and, with snapshots, at any snapshot) on the paths
  // a viewport shows: their people are drawn in their colour, their spheres stronger.
  function seenRegions(list, time) {
    var seen = {};
    list.forEach(function (track) {
      var path = track.path, duration = path.times[path.times.length - 1];
      segmentAt(path, time * duration).forEach(function (r) { seen[r] = true; });
      track.snapshots.forEach(function (s) { segmentAt(path, s.time).forEach(function (r) { seen[r] = true; }); });
    });
    return seen;
  }
  function highlight(seen) {
    regions.forEach(function (r, i) {
      var on = !!seen[i];
      r.mesh.material.opacity = on ? 0.42 : 0.16;
      if (r.human >= 0 && people[r.human])
        people[r.human].mesh.material.color.copy(on ? people[r.human].colour : UNSEEN_PERSON);
    });
  }

  // --- views ---------------------------------------------------------------------------------
  var container = document.getElementById("views");
  var renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  container.appendChild(renderer.domElement);
  var eyeDirection = new THREE.Vector3(1.0, -1.5, 1.1);
  if (settings.view) {
    var d = settings.view.split(",").map(Number);
    if (d.length === 3 && d.every(isFinite)) eyeDirection.set(d[0], d[1], d[2]);
  }
  eyeDirection.normalize();
  var viewCamera = new THREE.PerspectiveCamera(38, 1, 0.02, 200);
  viewCamera.position.copy(centre.clone().add(eyeDirection.multiplyScalar(radius / Math.sin(19 * Math.PI / 180) * 0.95)));
  viewCamera.lookAt(centre);
  var controls = new THREE.OrbitControls(viewCamera, renderer.domElement);
  controls.target.copy(centre);
  controls.update();

  function viewports() {
    var list = tracks.filter(function (t, i) { return shown.indexOf(i) >= 0; });
    if (!settings.side || list.length < 2) return [{tracks: list}];
    return list.map(function (t) { return {tracks: [t]}; });
  }

  var legends = document.getElementById("legends");
  function percent(x) { return (100 * x).toFixed(1) + " %"; }
  function describe(path) {
    return path.id + ": violation " + percent(path.violation_fraction) + ", length " +
           path.length.toFixed(2);
  }
  function drawLegends(views, width) {
    legends.innerHTML = "";
    views.forEach(function (v, i) {
      var div = document.createElement("div");
      div.className = "legend";
      div.style.left = (i * width / views.length + 6) + "px";
      if (v.tracks.length === 0) div.textContent = data.title;
      v.tracks.forEach(function (t, j) {
        var line = document.createElement("div");
        line.textContent = (j === 0 && views.length === 1 ? data.title + " | " : "") + describe(t.path);
        div.appendChild(line);
      });
      legends.appendChild(div);
    });
  }

  var time = settings.time;
  var probes = [];
  function render() {
    var width = window.innerWidth, height = window.innerHeight;
    renderer.setSize(width, height);
    var views = viewports();
    renderer.setScissorTest(true);
    probes = [];
    views.forEach(function (v, i) {
      var x = Math.floor(i * width / views.length), w = Math.floor(width / views.length);
      v.tracks.forEach(function (t) { placeRobot(t, time * t.path.times[t.path.times.length - 1]); });
      highlight(seenRegions(v.tracks, time));
      viewCamera.aspect = w / height;
      viewCamera.updateProjectionMatrix();
      viewCamera.layers.set(0);
      v.tracks.forEach(function (t) { viewCamera.layers.enable(t.layer); });
      renderer.setViewport(x, 0, w, height);
      renderer.setScissor(x, 0, w, height);
      renderer.render(scene, viewCamera);
      function probe(kind, name, point) {
        var s = point.clone().project(viewCamera);
        if (s.z < -1 || s.z > 1) return;
        probes.push([kind, Math.round(x + (s.x + 1) / 2 * w), Math.round((1 - s.y) / 2 * height), name]);
      }
      people.forEach(function (p) { if (p) probe("person", p.name, p.probe); });
      v.tracks.forEach(function (t) {
        var axis = new THREE.Vector3(0, 0, camera.range * 0.55).applyQuaternion(t.cone.quaternion);
        probe("cone", t.path.id, t.cone.position.clone().add(axis));
      });
    });
    drawLegends(views, width);
    document.getElementById("clock").textContent = tracks.length ? (100 * time).toFixed(0) + " %" : "";
    // Every frame reports itself: a headless window resizes once after loading, and the
    // renderer reads the probes of the last frame.
    console.log("privmap-view: frame " + width + " " + height);
    probes.forEach(function (p) { console.log("privmap-view: probe " + p.join(" ")); });
    console.log("privmap-view: ok");
    if (document.title.indexOf("privmap-view: error") !== 0) document.title = "privmap-view: ok";
  }

  // --- controls ------------------------------------------------------------------------------
  var slider = document.getElementById("time");
  slider.value = Math.round(time * 1000);
  slider.addEventListener("input", function () { time = slider.value / 1000; render(); });
  document.getElementById("side").checked = settings.side;
  document.getElementById("side").addEventListener("change", function (e) { settings.side = e.target.checked; render(); });
  var edgesBox = document.getElementById("edges");
  edgesBox.checked = settings.edges;
  edgesBox.disabled = !edgeLayer;
  edgesBox.addEventListener("change", function (e) { if (edgeLayer) edgeLayer.visible = e.target.checked; render(); });
  var toggles = document.getElementById("toggles");
  data.paths.forEach(function (p, i) {
    var label = document.createElement("label"), box = document.createElement("input");
    box.type = "checkbox";
    box.checked = shown.indexOf(i) >= 0;
    box.addEventListener("change", function () {
      shown = shown.filter(function (j) { return j !== i; });
      if (box.checked) shown.push(i);
      shown.sort(function (a, b) { return a - b; });
      render();
    });
    label.appendChild(box);
    label.appendChild(document.createTextNode(" " + p.id));
    toggles.appendChild(label);
  });
  var playing = false, last = 0;
  var playButton = document.getElementById("play");
  function step(now) {
    if (!playing) return;
    var longest = Math.max.apply(null, tracks.map(function (t) { return t.path.times[t.path.times.length - 1]; }).concat([1e-9]));
    if (last) time += (now - last) / 1000 / Math.max(4, longest);  // at least 4 s per play
    last = now;
    if (time >= 1) { time = 1; playing = false; playButton.innerHTML = "&#9654; play"; }
    slider.value = Math.round(time * 1000);
    render();
    if (playing) requestAnimationFrame(step);
  }
  playButton.addEventListener("click", function () {
    playing = !playing;
    playButton.innerHTML = playing ? "&#10074;&#10074; pause" : "&#9654; play";
    if (playing) { if (time >= 1) time = 0; last = 0; requestAnimationFrame(step); }
  });
  controls.addEventListener("change", render);
  window.addEventListener("resize", render);

  render();
})();
