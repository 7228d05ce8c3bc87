function failed = leversc_offline_tests(lbinDir)
%LEVERSC_OFFLINE_TESTS  The client's /loadfig encoding, checked byte for byte against SPEC §6
%   and against requests the original Python client sent (lbinDir: src/test/resources/lbin).
%   No viewer needed. Prints one line per case and 'N passed, N failed'.
  here = fileparts(mfilename('fullpath'));
  addpath(fileparts(here));
  cases = {
    'the two-channel fixture is encoded byte for byte as the original client sent it', @() fixture_two(lbinDir)
    'every uint8 voxel sits at c + n(x + X(y + Y z)) of its part, channels four to a part', @uint8_layout
    'time points follow each other, each with all its channel parts', @timelapse_layout
    'uint16 is sent little-endian at twice the offset, raw values kept', @uint16_layout
    'a 1-channel header keeps its lists lists (names, sizes, value range)', @one_channel_header
    'other types are mapped per channel from min…max, over all time points', @normalization
    'bad images and imD fields are refused with a message naming them', @bad_input
    'nested assignment of a dependent property reads once and writes once', @nested_assignment
    'the Java 8 way of reading an answer gives its bytes unchanged', @stream_through_file
    'a PNG answer (viewers without the raw form) is decoded to H×W×3 uint8', @png_frame
  };
  [~, failed] = run_cases(cases);
end

function [header, lbins] = decode(chunks, contentType)
  parts = parse_multipart([chunks{:}], contentType);
  check(strcmp(parts(1).name, 'header') && strcmp(parts(1).type, 'application/json'), ...
        'the first part must be the JSON header');
  header = jsondecode(native2unicode(parts(1).data, 'UTF-8'));
  lbins = parts(2:end);
  for k = 1:numel(lbins)
    check(strcmp(lbins(k).name, 'lbins') && strcmp(lbins(k).type, 'application/octet-stream'), ...
          'part %d must be an octet-stream named lbins', k + 1);
    check(strcmp(lbins(k).filename, sprintf('lbin%d', k - 1)), 'part %d is named %s', k + 1, ...
          lbins(k).filename);
  end
end

function h = lbin_header(part)
  b = double(part.data(1:8));
  h = b(1:2:end) * 256 + b(2:2:end);  % four big-endian uint16
end

function fixture_two(lbinDir)
  d = fullfile(lbinDir, 'two');
  expected = jsondecode(fileread(fullfile(d, 'expected.json')));
  X = expected.Dimensions(1); Y = expected.Dimensions(2); Z = expected.Dimensions(3);
  im = zeros(Y, X, Z, 2, 'uint8');
  for c = 1:2
    fid = fopen(fullfile(d, sprintf('two_channel%d.u8', c - 1)), 'r');
    raw = fread(fid, Inf, '*uint8');
    fclose(fid);
    im(:, :, :, c) = permute(reshape(raw, X, Y, Z), [2 1 3]);  % x fastest → (y, x, z)
  end
  imD = struct('PixelPhysicalSize', [0.5 0.5 2.0], 'ChannelNames', {{'ramp', 'noise'}});
  [chunks, contentType] = leversc.encode_loadfig(im, imD);
  [header, lbins] = decode(chunks, contentType);
  fid = fopen(fullfile(d, 'loadfig.body'), 'r');
  body = fread(fid, Inf, '*uint8');
  fclose(fid);
  headers = jsondecode(fileread(fullfile(d, 'loadfig.headers.json')));
  theirs = parse_multipart(body, headers.Content_Type);
  theirHeader = jsondecode(native2unicode(theirs(1).data, 'UTF-8'));
  for f = {'Dimensions', 'NumberOfChannels', 'ChannelNames', 'PixelPhysicalSize', 'PixelFormat'}
    check(isequal(header.(f{1}), theirHeader.(f{1})), 'header.%s differs from the fixture''s', ...
        f{1});
  end
  check(numel(lbins) == numel(theirs) - 1, '%d lbin parts, the fixture has %d', numel(lbins), ...
        numel(theirs) - 1);
  for k = 1:numel(lbins)
    check(isequal(lbins(k).data, theirs(k + 1).data), ...
        'lbin part %d differs from the fixture''s', k);
  end
  % The ramp channel tells where each voxel is: x + 10y + 100z before scaling.
  check(im(3, 5, 4, 1) == floor(255 * (4 + 10 * 2 + 100 * 3) / (8 + 60 + 400)), ...
        'the fixture''s ramp is not at im(y+1, x+1, z+1)');
end

function uint8_layout()
  rand('seed', 7); %#ok<RAND>
  Y = 5; X = 6; Z = 3; C = 6;
  im = uint8(floor(rand(Y, X, Z, C) * 256));
  [chunks, contentType, sent] = leversc.encode_loadfig(im, struct());
  [header, lbins] = decode(chunks, contentType);
  check(isequal(header.Dimensions(:)', [X Y Z]), 'Dimensions %s', mat2str(header.Dimensions));
  check(header.NumberOfChannels == C && strcmp(header.PixelFormat, 'uint8'), 'channels or format');
  check(isequal(header.ChannelNames(:)', arrayfun(@(c) sprintf('Channel %d', c), 1:C, ...
      'UniformOutput', false)), ...
        'default names');
  check(isequal(header.PixelPhysicalSize(:)', [1 1 1]), 'default voxel size');
  check(isequal(sent, struct('Dimensions', [X Y Z], 'NumberOfChannels', C, 'ChannelNames', ...
      {header.ChannelNames(:)'}, ...
        'PixelPhysicalSize', [1 1 1], 'PixelFormat', 'uint8', 'NumberOfFrames', 1)), ...
        'the header returned');
  check(numel(lbins) == 2, '6 channels go in 2 parts (4 + 2), got %d', numel(lbins));
  firsts = [1 5];
  for k = 1:2
    n = min(4, C - firsts(k) + 1);
    check(isequal(lbin_header(lbins(k)), [n X Y Z]), 'part %d header %s', k, ...
        mat2str(lbin_header(lbins(k))));
    data = lbins(k).data(9:end);
    check(numel(data) == n * X * Y * Z, 'part %d has %d data bytes', k, numel(data));
    for z = 0:Z - 1
      for y = 0:Y - 1
        for x = 0:X - 1
          for c = 0:n - 1
            offset = c + n * (x + X * (y + Y * z));
            check(data(offset + 1) == im(y + 1, x + 1, z + 1, firsts(k) + c), ...
                  'part %d voxel (%d,%d,%d) channel %d', k, x, y, z, c);
          end
        end
      end
    end
  end
end

function timelapse_layout()
  Y = 3; X = 4; Z = 2; C = 5; T = 3;
  im = zeros(Y, X, Z, C, T, 'uint8');
  for t = 1:T
    for c = 1:C
      im(:, :, :, c, t) = uint8(reshape(1:Y * X * Z, Y, X, Z) + 40 * c + 7 * t);
    end
  end
  imD = struct('NumberOfFrames', T, 'NumberOfChannels', C, 'Dimensions', [X Y Z]);
  [chunks, contentType] = leversc.encode_loadfig(im, imD);
  [header, lbins] = decode(chunks, contentType);
  check(header.NumberOfFrames == T, 'NumberOfFrames %d', header.NumberOfFrames);
  check(numel(lbins) == 2 * T, '%d parts for %d time points of 4 + 1 channels', numel(lbins), T);
  for t = 1:T
    for g = 1:2
      part = lbins(2 * (t - 1) + g);
      chs = (4 * (g - 1) + 1):min(4 * g, C);
      n = numel(chs);
      check(isequal(lbin_header(part), [n X Y Z]), 'time %d part %d header', t, g);
      expected = permute(im(:, :, :, chs, t), [4 2 1 3]);
      check(isequal(part.data(9:end), expected(:)'), 'time %d part %d data', t, g);
    end
  end
end

function uint16_layout()
  Y = 4; X = 3; Z = 2; C = 2;
  im = uint16(reshape(0:Y * X * Z * C - 1, Y, X, Z, C)) * 997 + 3;  % up to ~47 000
  [chunks, contentType] = leversc.encode_loadfig(im, struct('PixelFormat', 'uint16'));
  [header, lbins] = decode(chunks, contentType);
  check(strcmp(header.PixelFormat, 'uint16'), 'PixelFormat %s', header.PixelFormat);
  check(numel(lbins) == 1 && isequal(lbin_header(lbins(1)), [C X Y Z]), 'one part of 2 channels');
  data = double(lbins(1).data(9:end));
  check(numel(data) == 2 * C * X * Y * Z, '%d data bytes', numel(data));
  for z = 0:Z - 1
    for y = 0:Y - 1
      for x = 0:X - 1
        for c = 0:C - 1
          offset = c + C * (x + X * (y + Y * z));
          value = data(2 * offset + 1) + 256 * data(2 * offset + 2);  % little-endian
          check(value == double(im(y + 1, x + 1, z + 1, c + 1)), ...
              'voxel (%d,%d,%d) channel %d: %d', ...
                x, y, z, c, value);
        end
      end
    end
  end
  % 'auto' sends non-8-bit types at 16 bits: whole numbers in 0…65535 as they are, other
  % arrays mapped to 0…65535.
  [chunks, contentType] = leversc.encode_loadfig(double(im), struct());
  [header, lbins] = decode(chunks, contentType);
  check(strcmp(header.PixelFormat, 'uint16'), 'auto for double: %s', header.PixelFormat);
  d = double(lbins(1).data(9:end));
  check(isequal(d(1:2:end) + 256 * d(2:2:end), data(1:2:end) + 256 * data(2:2:end)), ...
        'whole numbers in a double array are sent as they are');
  [chunks, contentType] = leversc.encode_loadfig(double(im) - 0.5, struct());
  [~, lbins] = decode(chunks, contentType);
  d = double(lbins(1).data(9:end));
  values = d(1:2:end) + 256 * d(2:2:end);
  check(min(values) == 0 && max(values) == 65535, 'fractions → 0…65535, got %d…%d', min(values), ...
      max(values));
  [u, scale] = leversc.to_uint16(int32([-1 5]));
  check(isequal(u, uint16([0 6])) && isequal(scale, [-1 1]), ...
      'negative whole numbers are shifted by the minimum, RawScale [-1 1]');
  [u, scale] = leversc.to_uint16([-0.5 1.5]);
  check(isequal(u, uint16([0 65535])) && max(abs(scale - [-0.5 2 / 65535])) < 1e-15, ...
      'fractions are quantized, RawScale [lo (hi - lo)/65535]');
end

function one_channel_header()
  im = uint16(magic(4));
  [chunks, contentType] = leversc.encode_loadfig(im, struct('ChannelNames', 'nuclei', ...
      'PixelPhysicalSize', [0.5; 0.5; 2], 'PixelFormat', 'uint16', 'ValueRange', [0 100]));
  parts = parse_multipart([chunks{:}], contentType);
  text = native2unicode(parts(1).data, 'UTF-8');
  check(~isempty(strfind(text, '"ChannelNames":["nuclei"]')), 'names: %s', text);
  check(~isempty(strfind(text, '"PixelPhysicalSize":[0.5,0.5,2]')), 'voxel size: %s', text);
  check(~isempty(strfind(text, '"ValueRange":[[0,100]]')), 'value range: %s', text);
  check(~isempty(strfind(text, '"Dimensions":[4,4,1]')), 'dimensions: %s', text);
  check(~isempty(strfind(text, '"NumberOfChannels":1')), 'channels: %s', text);
end

function normalization()
  a = reshape([-2 NaN 0 6 Inf 2], 1, 3, 1, 2);  % channel 1: -2 NaN 0, channel 2: 6 Inf 2
  u8 = leversc.to_uint8(a);
  check(isequal(reshape(u8(:, :, 1, 1), 1, []), uint8([0 0 255])), 'channel 1 %s', mat2str(u8(:, ...
      :, 1, 1)));
  check(isequal(reshape(u8(:, :, 1, 2), 1, []), uint8([255 0 0])), 'channel 2 %s', mat2str(u8(:, ...
      :, 1, 2)));
  check(isequal(leversc.to_uint8(true(2)), uint8(255 * ones(2))), 'logical → 255');
  check(isequal(leversc.to_uint8(5 * ones(2, 2)), zeros(2, 2, 'uint8')), ...
        'a constant channel → 0');
  check(isequal(leversc.to_uint16(uint16([7 70000])), uint16([7 65535])), 'uint16 kept as it is');
  % Over all time points: channel 1 spans 0…10 over t = 1, 2.
  t = cat(5, [0 5], [10 10]);
  check(isequal(squeeze(leversc.to_uint8(t))', uint8([0 128; 255 255])), 'over time %s', ...
        mat2str(squeeze(leversc.to_uint8(t))));
end

function bad_input()
  im = zeros(2, 3, 4, 'uint8');
  check_error(@() leversc.encode_loadfig(im, struct('PixelPhysicalSize', [1 2])), ...
      'leversc:badImage', 'PixelPhysicalSize');
  check_error(@() leversc.encode_loadfig(im, struct('PixelPhysicalSize', [1 0 1])), ...
      'leversc:badImage', 'PixelPhysicalSize');
  check_error(@() leversc.encode_loadfig(im, struct('ChannelNames', {{'a', 'b'}})), ...
      'leversc:badImage', '2 names for 1 channels');
  check_error(@() leversc.encode_loadfig(im, struct('Dimensions', [2 3 4])), 'leversc:badImage', ...
      'Dimensions');
  check_error(@() leversc.encode_loadfig(im, struct('PixelFormat', 'float32')), ...
      'leversc:badImage', 'PixelFormat');
  check_error(@() leversc.encode_loadfig(zeros(2, 2, 2, 2, 2, 2)), 'leversc:badImage', ...
      '6 dimensions');
  check_error(@() leversc.encode_loadfig(zeros(2, 0, 2)), 'leversc:badImage', 'empty axis');
  check_error(@() leversc.encode_loadfig(complex(ones(2), ones(2))), 'leversc:badImage', 'real');
  check_error(@() leversc.encode_loadfig({1}), 'leversc:badImage', 'cell');
  check_error(@() leversc.encode_loadfig(zeros(1, 65536, 'uint8')), 'leversc:badImage', '65535');
  check_error(@() leversc.encode_loadfig(im, struct('PixelFormat', 'uint16', 'ValueRange', ...
      [5 1])), ...
              'leversc:badImage', 'ValueRange');
end

function nested_assignment()
  % The design the class relies on: a Dependent property with get and set methods makes
  % `obj.p.a(3) = v` one get, then one set of the whole modified value.
  o = counting_property();
  o.value.planeCenter(3) = 85;
  o.value.list(2).alpha = 1;
  check(isequal(o.stored.planeCenter, [1; 2; 85]), 'planeCenter %s', mat2str(o.stored.planeCenter));
  check(isequal([o.stored.list.alpha], [0.5 1]), 'alpha %s', mat2str([o.stored.list.alpha]));
  check(o.gets == 2 && o.sets == 2, '%d gets and %d sets for two assignments', o.gets, o.sets);
end

function stream_through_file()
  leversc.ensure_java();
  sent = uint8([0 1 127 128 200 255 10 13 0]);
  stream = javaObject('java.io.ByteArrayInputStream', typecast(sent, 'int8'));
  got = leversc.read_stream_through_file(stream);
  check(isequal(got(:)', sent), 'read %s', mat2str(got(:)'));
end

function png_frame()
  frame = uint8(reshape(mod(0:(5 * 7 * 3 - 1), 256), 5, 7, 3));
  tmp = [tempname() '.png'];
  imwrite(frame, tmp);
  fid = fopen(tmp, 'r');
  bytes = fread(fid, Inf, '*uint8');
  fclose(fid);
  delete(tmp);
  check(isequal(leversc.decode_png(bytes), frame), 'the decoded frame differs');
end
