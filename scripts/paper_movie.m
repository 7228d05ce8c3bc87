function nFrames = paper_movie(outDir, figNumber, frameSize)
%PAPER_MOVIE  The LEVERSC paper's movie from MATLAB or GNU Octave, with the leversc class.
%
%   paper_movie                          frames of 640×480 in ./paper_movie/frame_001.png …
%   paper_movie(outDir, figNumber, [width height])
%
%   Render parameters, UI off, zoom 0 → 0.4 in 10 frames, turn 180° about y in 50, sweep a
%   behind-plane clip from slice 85 to 50 in 20, turn back by 50 delta rotations, then sweep
%   the slice through the stack in 20: 150 frames, written as PNG files (imwrite, in both
%   environments). The volume is made here: a spheroid of nuclei seen through a
%   Laplacian-of-Gaussian filter, as the viewer's built-in sample, on a 96×96×100 grid.
%   A viewer is started for figNumber (default 9) where none answers, at the frame size,
%   and stopped at the end.

if nargin < 1 || isempty(outDir), outDir = 'paper_movie'; end
if nargin < 2 || isempty(figNumber), figNumber = 9; end
if nargin < 3 || isempty(frameSize), frameSize = [640 480]; end
addpath(fullfile(fileparts(fileparts(mfilename('fullpath'))), 'matlab-client'));
if ~exist(outDir, 'dir'), mkdir(outDir); end

[im, imD] = spheroid(96, 100);
lsc = leversc(im, imD, figNumber, 'StartArgs', {sprintf('--size=%dx%d', frameSize)});
cleanup = onCleanup(@() lsc.close());  % on errors too

% Render parameters: nucleus interiors solid green, their rims thin magenta shells.
lsc.renderParams(1).color_ = [0; 1; 0.4];
lsc.renderParams(1).dark = 0.04;
lsc.renderParams(1).medium = 0.27;
lsc.renderParams(1).bright = 0.5;
lsc.renderParams(1).alpha = 1;
lsc.renderParams(2).color_ = [1; 0.2; 0.8];
lsc.renderParams(2).dark = 0.25;
lsc.renderParams(2).medium = 0.6;
lsc.renderParams(2).bright = 1;
lsc.renderParams(2).alpha = 0.6;

% UI off: no sidebar, toolbar, time control, plane grid or readout in the frames.
ui = lsc.uiParams;
for f = fieldnames(ui)'
  ui.(f{1}) = 'none';
end
lsc.uiParams = ui;

lsc.viewParams.worldRot = reshape(eye(4), 16, 1);
lsc.viewParams.pan = [0; 0];
lsc.viewParams.bgColor = [0; 0; 0];
lsc.viewParams.sampleRate = 1;
lsc.viewParams.clipMode = 0;
lsc.viewParams.planeCenter = (size(im, [2 1 3])' - 1) / 2;

nFrames = 0;
% Zoom in.
for zoom = linspace(0, 0.4, 10)
  lsc.viewParams.zoom = zoom;
  nFrames = write_frame(lsc, outDir, nFrames);
end

% Turn 180° about y.
for angle = (1:50) * 180 / 50
  lsc.viewParams.worldRot = reshape(yrotate(angle), 16, 1);
  nFrames = write_frame(lsc, outDir, nFrames);
end

% Turned, the last slices face the camera: a behind-plane clip sweeps from there to the centre.
lsc.viewParams.clipMode = 1;
for z = linspace(85, 50, 20)
  lsc.viewParams.planeCenter(3) = z;
  nFrames = write_frame(lsc, outDir, nFrames);
end

% Turn back by delta rotations of the current view.
dRot = yrotate(-180 / 50);
for k = 1:50
  worldRot = reshape(lsc.viewParams.worldRot, 4, 4);
  lsc.viewParams.worldRot = reshape(dRot * worldRot, 16, 1);
  nFrames = write_frame(lsc, outDir, nFrames);
end

% Facing the stack again: the slice moves from the back towards the camera.
lsc.viewParams.clipMode = 2;
for z = linspace(size(im, 3) - 1, 0, 20)
  lsc.viewParams.planeCenter(3) = z;
  nFrames = write_frame(lsc, outDir, nFrames);
end

lsc.close();
fprintf('wrote %d frames of %dx%d to %s\n', nFrames, frameSize(1), frameSize(2), outDir);
end

function n = write_frame(lsc, outDir, n)
n = n + 1;
imwrite(get_rendered_frame(lsc), fullfile(outDir, sprintf('frame_%03d.png', n)));
end

function R = yrotate(degrees)
% A rotation about y as a 4×4 transform (makehgtform('yrotate', …) of MATLAB, which Octave
% lacks).
a = degrees * pi / 180;
R = [cos(a) 0 sin(a) 0; 0 1 0 0; -sin(a) 0 cos(a) 0; 0 0 0 1];
end

function [im, imD] = spheroid(n, nz)
% Nuclei (Gaussian blobs) packed in a sphere in an 80 µm cube, filtered with a
% scale-normalized Laplacian of Gaussian: channel 1 the positive response (interiors),
% channel 2 the negative one (rims). Closed form, deterministic, the same in MATLAB and Octave.
vox = [80 / n, 80 / n, 80 / nz];
filterSigma = 1.5;
radius = 27;
u = zeros(1, 100000);  % Park–Miller uniforms: exact in doubles, the same everywhere
seed = 20220126;
for k = 1:numel(u)
  seed = mod(16807 * seed, 2147483647);
  u(k) = seed / 2147483647;
end
next = 0;
nuclei = zeros(0, 5);
attempts = 0;
while size(nuclei, 1) < 140 && attempts < 20000
  attempts = attempts + 1;
  p = (u(next + (1:3)) * 2 - 1) * radius;
  next = next + 3;
  if sum(p .^ 2) > radius ^ 2, continue; end
  sigma = 1.8 + 0.9 * u(next + 1);
  amplitude = 0.6 + 0.4 * u(next + 2);
  next = next + 2;
  if ~isempty(nuclei)
    d2 = sum((nuclei(:, 1:3) - p) .^ 2, 2);
    if any(d2 < (1.9 * (nuclei(:, 4) + sigma)) .^ 2), continue; end
  end
  nuclei(end + 1, :) = [p + 40, sigma, amplitude]; %#ok<AGROW>
end
response = zeros(n, n, nz);  % (y, x, z)
dims = [n n nz];
for k = 1:size(nuclei, 1)
  c = nuclei(k, 1:3);
  s2 = nuclei(k, 4) ^ 2 + filterSigma ^ 2;
  reach = 4 * sqrt(s2);
  lo = max(1, floor((c - reach) ./ vox) + 1);
  hi = min(dims, ceil((c + reach) ./ vox) + 1);
  xs = ((lo(1):hi(1)) - 0.5) * vox(1) - c(1);
  ys = ((lo(2):hi(2)) - 0.5) * vox(2) - c(2);
  zs = ((lo(3):hi(3)) - 0.5) * vox(3) - c(3);
  [X, Y, Z] = meshgrid(xs, ys, zs);  % (y, x, z), as im is indexed
  r2 = X .^ 2 + Y .^ 2 + Z .^ 2;
  rows = lo(2):hi(2);
  cols = lo(1):hi(1);
  slices = lo(3):hi(3);
  response(rows, cols, slices) = response(rows, cols, slices) ...
      + nuclei(k, 5) * exp(-r2 / (2 * s2)) .* (3 - r2 / s2);
end
im = cat(4, max(response, 0), max(-response, 0));
imD = struct('PixelPhysicalSize', vox, 'ChannelNames', {{'LoG positive', 'LoG negative'}});
% Sent at 8 bits: the client maps each channel's own min…max onto 0…255.
im = leversc.to_uint8(im);
end
