function failed = leversc_viewer_tests(figNumber, tokenFigure)
%LEVERSC_VIEWER_TESTS  The client against a real headless viewer that it starts itself on
%   figure figNumber (and, for the token, on tokenFigure); both are stopped at the end.
%   Prints one line per case and 'N passed, N failed'.
  here = fileparts(mfilename('fullpath'));
  addpath(fileparts(here));
  start = {'StartArgs', {'--headless', '--renderer=cpu', '--size=96x72'}};
  ctx.figNumber = figNumber;
  ctx.tokenFigure = tokenFigure;
  ctx.start = start;
  ctx.lsc = [];
  cases = {
    'leversc starts leverjs on port 3000 + figNumber when no viewer answers', @() starts_viewer(ctx)
    'a (y, x, z, c) upload: /pick values equal im(y+1, x+1, z+1, c) at the picked voxel', @() pick_matches_array(ctx)
    'every viewParams field round-trips through nested assignment', @() view_round_trip(ctx)
    'every renderParams field of a channel round-trips; the others are untouched', @() render_round_trip(ctx)
    'every uiParams field round-trips (strings and logicals)', @() ui_round_trip(ctx)
    'the paper''s nested assignments, on a 1-channel image too', @() paper_assignments(ctx)
    'refusals are errors carrying the viewer''s message, and change nothing', @() refusals(ctx)
    'get_rendered_frame is H×W×3 uint8 of the drawn view', @() rendered_frame(ctx)
    'a uint16 upload is shown (at 16 bits, or at 8 after the viewer refused 16)', @() uint16_upload(ctx)
    'double and int16 data: pick''s raw and /info''s ValueRange are the array''s own values', @() own_values(ctx)
    'with a token, requests carry it and requests without it are refused', @() token(ctx)
    'close stops the viewer leversc started', @() closes(ctx)
  };
  [~, failed] = run_cases(cases);
  % Whatever failed, stop what this run started.
  for n = [figNumber tokenFigure]
    try
      v = leversc([], [], n, 'Start', false, 'Token', token_for(ctx, n));
      kill_viewer(v);
    catch
    end
  end
end

function t = token_for(ctx, n)
  t = '';
  if n == ctx.tokenFigure, t = 'secret-token'; end
end

function kill_viewer(v)
  pid = v.info().pid;
  system(sprintf('kill %d', pid));
end

function lsc = viewer(ctx)
  % The one client of the main figure (a handle: the first case creates it).
  persistent client
  if isempty(client)
    client = leversc([], [], ctx.figNumber, ctx.start{:});
  end
  lsc = client;
end

function starts_viewer(ctx)
  try
    leversc([], [], ctx.figNumber, 'Start', false);
    error('check:failed', 'a viewer already answers on figure %d', ctx.figNumber);
  catch err
    check(strcmp(err.identifier, 'leversc:noViewer'), 'before starting: %s', err.message);
  end
  lsc = viewer(ctx);
  s = info(lsc);  % the function form of each method too: info, pick, close
  check(s.figure == ctx.figNumber && s.port == 3000 + ctx.figNumber, 'figure %d port %d', ...
      s.figure, s.port);
  check(strcmp(s.title, sprintf('figure %d', ctx.figNumber)), 'title %s', s.title);
  check(isempty(s.image), 'a fresh viewer shows no image');
  check(strcmp(lsc.url, sprintf('http://localhost:%d', 3000 + ctx.figNumber)), 'url %s', lsc.url);
end

function im = test_image()
  % Every side different, five channels (two lbin parts), values random per voxel.
  rand('seed', 17); %#ok<RAND>
  im = uint8(floor(rand(7, 9, 5, 5) * 256));  % (y, x, z, c): Y = 7, X = 9, Z = 5
end

function pick_matches_array(ctx)
  lsc = viewer(ctx);
  im = test_image();
  names = {'a', 'b', 'c', 'd', 'e'};
  image = lsc.show(im, struct('PixelPhysicalSize', [1 1 1], 'ChannelNames', {names}));
  check(isequal(image.Dimensions(:)', [9 7 5]), 'Dimensions %s: x is size(im, 2)', ...
      mat2str(image.Dimensions));
  check(image.NumberOfChannels == 5 && isequal(image.ChannelNames(:)', names), 'channels');
  seen = zeros(0, 3);
  for clip = [0 2]
    for z = [0 2 4]
      lsc.viewParams = struct('worldRot', reshape(eye(4), 16, 1), 'zoom', 0, 'pan', [0 0], ...
                              'clipMode', clip, 'planeCenter', [4 3 z]);
      for px = 8:8:88
        for py = 6:10:66
          p = lsc.pick(px + 0.5, py + 0.5);
          if ~p.inside, continue; end
          v = p.voxel(:)';
          check(v(3) == z, 'the plane is at z = %d, the pick at %s', z, mat2str(v));
          expected = double(squeeze(im(v(2) + 1, v(1) + 1, v(3) + 1, :)));
          check(max(abs(p.values(:) - expected / 255)) < 1e-6, ...
                'voxel %s: values %s, im(y+1, x+1, z+1, :) is %s', mat2str(v), ...
                mat2str(round(p.values(:)' * 255)), mat2str(expected'));
          if isfield(p, 'raw') && ~isempty(p.raw)
            check(isequal(p.raw(:), expected), 'voxel %s: raw %s', mat2str(v), mat2str(p.raw(:)'));
          end
          seen(end + 1, :) = v; %#ok<AGROW>
        end
      end
    end
  end
  check(size(seen, 1) >= 40, 'only %d picks inside the volume', size(seen, 1));
  check(numel(unique(seen(:, 1))) >= 6 && numel(unique(seen(:, 2))) >= 5 && numel(unique(seen(:, ...
      3))) == 3, ...
        'the picks do not cover the volume');
  % Screen right is +x, screen down is +y (SPEC §3): the columns and rows of im.
  lsc.viewParams.clipMode = 2;
  a = pick(lsc, 20, 36); b = lsc.pick(76, 36); c = lsc.pick(48, 10); d = lsc.pick(48, 62);
  check(b.voxel(1) > a.voxel(1) && a.voxel(2) == b.voxel(2), 'right is not +x: %s %s', ...
      mat2str(a.voxel'), mat2str(b.voxel'));
  check(d.voxel(2) > c.voxel(2) && c.voxel(1) == d.voxel(1), 'down is not +y: %s %s', ...
      mat2str(c.voxel'), mat2str(d.voxel'));
end

function view_round_trip(ctx)
  lsc = viewer(ctx);
  a = 0.3;
  rot = [cos(a) 0 sin(a) 0; 0 1 0 0; -sin(a) 0 cos(a) 0; 0 0 0 1];
  values = struct('worldRot', reshape(rot, 16, 1), 'zoom', 0.25, 'pan', [0.1; -0.2], ...
                  'bgColor', [0.1; 0.2; 0.3], 'clipMode', 1, 'planeCenter', [3; 2.5; 1], ...
                  'sampleRate', 1.5, 'time', 0, 'renderMode', 'mip', 'level', 0);
  fields = fieldnames(lsc.viewParams);
  for k = 1:numel(fields)
    f = fields{k};
    check(isfield(values, f), 'viewParams.%s has no test value', f);
    before = lsc.viewParams;
    lsc.viewParams.(f) = values.(f);
    after = lsc.viewParams;
    check(isequal(after.(f), ...
        values.(f)) || (isnumeric(values.(f)) && max(abs(after.(f) - values.(f))) < 1e-12), ...
          'viewParams.%s is %s after setting %s', f, as_text(after.(f)), as_text(values.(f)));
    others = setdiff(fields, {f});
    for o = others'
      check(isequal(after.(o{1}), before.(o{1})), 'setting %s changed %s', f, o{1});
    end
  end
  % Nested parts of fields.
  lsc.viewParams.pan(2) = 0.05;
  lsc.viewParams.bgColor(1) = 0.9;
  lsc.viewParams.planeCenter(3) = 4;
  v = lsc.viewParams;
  check(isequal(v.pan, [0.1; 0.05]) && isequal(v.bgColor, ...
      [0.9; 0.2; 0.3]) && isequal(v.planeCenter, [3; 2.5; 4]), ...
        'indexed assignments: pan %s bgColor %s planeCenter %s', mat2str(v.pan), ...
        mat2str(v.bgColor), mat2str(v.planeCenter));
  % A 4×4 matrix is accepted as well as its 16 numbers.
  lsc.viewParams.worldRot = rot';
  check(max(abs(lsc.viewParams.worldRot - reshape(rot', 16, 1))) < 1e-12, ...
      'worldRot as a 4×4 matrix');
end

function render_round_trip(ctx)
  lsc = viewer(ctx);
  values = struct('alpha', 0.3, 'dark', 0.1, 'medium', 0.4, 'bright', 0.8, ...
                  'color_', [0.2; 0.4; 0.6], 'visible', false, 'lut', 'fire', ...
                  'gamma', 0.7, 'labels', true, 'hiddenLabels', [3; 5], 'soloLabel', 4);
  check(numel(lsc.renderParams) == 5, 'five channels, %d render parameter sets', ...
      numel(lsc.renderParams));
  fields = fieldnames(lsc.renderParams);
  for k = 1:numel(fields)
    f = fields{k};
    check(isfield(values, f), 'renderParams.%s has no test value', f);
    before = lsc.renderParams;
    lsc.renderParams(3).(f) = values.(f);
    after = lsc.renderParams;
    check(isequal(after(3).(f), ...
        values.(f)) || (isnumeric(values.(f)) && max(abs(after(3).(f) - values.(f))) < 1e-12), ...
          'renderParams(3).%s is %s', f, as_text(after(3).(f)));
    for c = [1 2 4 5]
      check(isequal(after(c), before(c)), 'setting channel 3 changed channel %d', c);
    end
  end
  lsc.renderParams(3).visible = true;
  lsc.renderParams(5).color_(2) = 1;
  r = lsc.renderParams;
  check(r(3).visible == true && r(5).color_(2) == 1, 'visible or color_(2)');
  whole = r;
  whole(1).alpha = 0.7;
  lsc.renderParams = whole;
  check(isequal(lsc.renderParams, whole), 'the whole set read back is what was posted');
end

function ui_round_trip(ctx)
  lsc = viewer(ctx);
  fields = fieldnames(lsc.uiParams);
  for f = {'sidebar', 'webToolbar', 'clockButton', 'planeGrid', 'coordinates'}
    check(any(strcmp(fields, f{1})), 'uiParams has no %s', f{1});
  end
  for k = 1:numel(fields)
    f = fields{k};
    lsc.uiParams.(f) = 'none';
    check(strcmp(lsc.uiParams.(f), 'none'), 'uiParams.%s hidden reads %s', f, lsc.uiParams.(f));
    lsc.uiParams.(f) = 'block';
    check(strcmp(lsc.uiParams.(f), 'block'), 'uiParams.%s shown reads %s', f, lsc.uiParams.(f));
  end
  lsc.uiParams.sidebar = false;
  check(strcmp(lsc.uiParams.sidebar, 'none'), 'false hides: %s', lsc.uiParams.sidebar);
  lsc.uiParams.sidebar = true;
  check(~strcmp(lsc.uiParams.sidebar, 'none'), 'true shows: %s', lsc.uiParams.sidebar);
end

function paper_assignments(ctx)
  lsc = viewer(ctx);
  lsc.renderParams(1).alpha = 1;
  lsc.viewParams.planeCenter(3) = 3;
  lsc.viewParams.worldRot = reshape(eye(4), 16, 1);
  check(lsc.renderParams(1).alpha == 1 && lsc.viewParams.planeCenter(3) == 3, ...
      'alpha or planeCenter');
  check(isequal(lsc.viewParams.worldRot, reshape(eye(4), 16, 1)), 'worldRot');
  % One channel: renderParams is a 1×1 struct, sent as one object (channel 1).
  lsc.show(uint8(magic(6)), struct('ChannelNames', {{'only'}}));
  lsc.renderParams(1).alpha = 0.5;
  lsc.renderParams.dark = 0.2;
  r = lsc.renderParams;
  check(numel(r) == 1 && r.alpha == 0.5 && r.dark == 0.2, 'one channel: alpha %g dark %g', ...
      r.alpha, r.dark);
  lsc.show(test_image());
end

function refusals(ctx)
  lsc = viewer(ctx);
  lsc.viewParams.zoom = 0.1;
  check_error(@() set_field(lsc, 'viewParams', 'zoom', 5), 'leversc:refused', 'zoom');
  check(lsc.viewParams.zoom == 0.1, 'a refused zoom changed the zoom');
  check_error(@() set_field(lsc, 'viewParams', 'clipMode', 7), 'leversc:refused', 'clipMode');
  check_error(@() set_field(lsc, 'viewParams', 'planeCenter', [1 2]), 'leversc:refused', ...
      'planeCenter');
  check_error(@() set_field(lsc, 'viewParams', 'worldRot', reshape(2 * eye(4), 16, 1)), ...
      'leversc:refused', 'worldRot');
  r = lsc.renderParams;
  r(6) = r(5);
  check_error(@() set_whole(lsc, 'renderParams', r), 'leversc:refused', 'renderParams');
  check_error(@() set_channel(lsc, 2, 'alpha', 3), 'leversc:refused', 'alpha');
  check(numel(lsc.renderParams) == 5, 'a refused update changed the channels');
  check_error(@() lsc.get_rendered_frame(0, 10), 'leversc:refused', 'width');
  err = check_error(@() lsc.show(uint8(ones(3, 3, 3)), struct('PixelFormat', 'uint16', ...
      'ChannelNames', {{'x', 'y'}})), ...
                    'leversc:badImage', 'ChannelNames');
  check(lsc.info().image.NumberOfChannels == 5, 'a refused upload replaced the image (%s)', ...
      err.message);
end

function set_field(lsc, kind, field, value)
  lsc.(kind).(field) = value;
end

function set_whole(lsc, kind, value)
  lsc.(kind) = value;
end

function set_channel(lsc, c, field, value)
  lsc.renderParams(c).(field) = value;
end

function rendered_frame(ctx)
  lsc = viewer(ctx);
  lsc.viewParams.zoom = -3;   % far away: the corners show the background
  lsc.viewParams.bgColor = [1; 0; 0];
  lsc.viewParams.clipMode = 0;
  f = get_rendered_frame(lsc);
  check(isa(f, 'uint8') && isequal(size(f), [72 96 3]), 'frame %s %s', class(f), mat2str(size(f)));
  check(isequal(squeeze(f(1, 1, :))', uint8([255 0 0])), 'corner %s, background red', ...
      mat2str(squeeze(f(1, 1, :))'));
  check(any(any(f(:, :, 2) > 0 | f(:, :, 3) > 0)), 'the volume is not in the frame');
  g = get_rendered_frame(lsc, 40, 30);
  check(isequal(size(g), [30 40 3]), 'offscreen %s', mat2str(size(g)));
  lsc.viewParams.bgColor = [0; 0; 0];
  f = get_rendered_frame(lsc);
  check(isequal(squeeze(f(1, 1, :))', uint8([0 0 0])), 'each frame after its change');
end

function own_values(ctx)
  lsc = viewer(ctx);
  im = reshape(linspace(-1.25, 2.4354, 6 * 5 * 4), 6, 5, 4);  % y × x × z, fractions
  im(2, 3, 2) = 2.4354;
  image = lsc.show(im, struct('PhysicalUnit', 'mm'));
  step = (max(im(:)) - min(im(:))) / 65535;
  check(abs(image.ValueRange(1) - min(im(:))) <= step && abs(image.ValueRange(2) - max(im(:))) ...
        <= step, 'ValueRange %s', mat2str(image.ValueRange));
  check(strcmp(image.PhysicalUnit, 'mm'), 'PhysicalUnit %s', image.PhysicalUnit);
  for z = 0:3
    lsc.viewParams = struct('worldRot', reshape(eye(4), 16, 1), 'zoom', 0, 'pan', [0 0], ...
                            'clipMode', 2, 'planeCenter', [2 2.5 z]);
    for px = 10:19:86
      p = lsc.pick(px + 0.5, 36.5);
      if ~p.inside, continue; end
      v = p.voxel(:)' + 1;
      want = im(v(2), v(1), v(3));
      check(abs(p.raw - want) <= step, 'voxel %s: raw %.17g, im has %.17g', mat2str(v - 1), ...
            p.raw, want);
    end
  end
  signed = int16(reshape(-300:7:(-300 + 7 * 59), 5, 4, 3));
  lsc.show(signed, struct());
  lsc.viewParams = struct('worldRot', reshape(eye(4), 16, 1), 'zoom', 0, 'pan', [0 0], ...
                          'clipMode', 2, 'planeCenter', [1.5 2 1]);
  p = lsc.pick(48, 36);
  v = p.voxel(:)' + 1;
  check(p.raw == double(signed(v(2), v(1), v(3))), 'int16: raw %g, im has %g', p.raw, ...
        double(signed(v(2), v(1), v(3))));
end

function uint16_upload(ctx)
  lsc = viewer(ctx);
  im = uint16(reshape(0:3:(4 * 5 * 3 - 1) * 3, 4, 5, 3)) * 100;  % 0…17 700, y × x × z
  warning('off', 'leversc:uint8Fallback');
  image = lsc.show(im, struct());
  warning('on', 'leversc:uint8Fallback');
  eightBit = strcmp(lsc.pixelFormat, 'uint8');
  check(eightBit || strcmp(lsc.pixelFormat, 'uint16'), 'sent as %s', lsc.pixelFormat);
  check(isequal(image.Dimensions(:)', [5 4 3]), 'Dimensions %s', mat2str(image.Dimensions));
  lsc.viewParams = struct('worldRot', reshape(eye(4), 16, 1), 'zoom', 0, 'pan', [0 0], ...
                          'clipMode', 2, 'planeCenter', [2 1.5 1]);
  p = lsc.pick(48, 36);
  v = p.voxel(:)' + 1;
  raw = double(im(v(2), v(1), v(3)));
  if eightBit
    u8 = leversc.to_uint8(im);
    expected = double(u8(v(2), v(1), v(3))) / 255;
    tolerance = 1e-6;
  else
    expected = raw / 17700;
    tolerance = 1e-4;
    check(isequal(p.raw, raw), 'raw %g, im has %g', p.raw, raw);
  end
  check(abs(p.values - expected) < tolerance, 'value %g at %s, expected %g (%d bits)', p.values, ...
        mat2str(v - 1), expected, 16 - 8 * eightBit);
  lsc.show(test_image());
end

function token(ctx)
  secret = token_for(ctx, ctx.tokenFigure);
  withToken = leversc(uint8(magic(4)), [], ctx.tokenFigure, 'Token', secret, ctx.start{:});
  check(withToken.info().image.NumberOfChannels == 1, 'with the token');
  cmdline = fileread(sprintf('/proc/%d/cmdline', withToken.info().pid));
  check(isempty(strfind(cmdline, secret)), 'the token is on the viewer''s command line');
  check_error(@() leversc([], [], ctx.tokenFigure, 'Token', '', 'Start', false), ...
              'leversc:refused', 'HTTP 401');
  check_error(@() leversc([], [], ctx.tokenFigure, 'Token', 'wrong', 'Start', false), ...
              'leversc:refused', 'Bearer');
  withToken.close();
end

function closes(ctx)
  lsc = viewer(ctx);
  close(lsc);
  check_error(@() leversc([], [], ctx.figNumber, 'Start', false), 'leversc:noViewer', ...
      'no viewer answers');
end

function s = as_text(x)
  % mat2str for numbers and logicals; Octave's refuses text, which some fields hold.
  if ischar(x)
    s = ['"' x '"'];
  else
    s = mat2str(x);
  end
end
