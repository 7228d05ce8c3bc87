classdef leversc < handle
  %LEVERSC  A figure of Leversc Viewer for Fiji, driven from MATLAB or GNU Octave.
  %
  %   lsc = leversc(im, imD)           shows im in figure 1 (port 3001)
  %   lsc = leversc(im, imD, figNumber) shows it in figure figNumber (port 3000 + figNumber)
  %   lsc = leversc([], [], figNumber)  connects to a figure without sending an image
  %   lsc = leversc(..., 'Name', value) options: 'StartArgs' (cell of leverjs options, e.g.
  %         {'--size=640x480'}), 'Start' (false: never start a viewer), 'Timeout' (seconds,
  %         60), 'Token' (default: getenv('LEVERSC_TOKEN'))
  %
  %   im is indexed as MATLAB images are: im(y, x, z, c) or im(y, x, z, c, t), so the voxel
  %   (x, y, z) of the viewer (0-based) is im(y+1, x+1, z+1, c). uint8 is sent as it is;
  %   logicals become 0/255; other types are sent at 16 bits where the viewer takes them and
  %   at 8 bits otherwise (imD.PixelFormat, below): uint16 and whole numbers in 0…65535 as
  %   they are, other arrays shifted by each channel's minimum (whole numbers) or quantized
  %   over its min…max, with the header's RawScale saying how, so that pick's raw and the
  %   viewer's numbers are im's own values (within one 16-bit step for fractions).
  %   imD (optional struct): PixelPhysicalSize [sx sy sz], PhysicalUnit ('µm' by default;
  %   'nm', 'mm', 'voxels', …), ChannelNames (cell of strings), PixelFormat ('auto', 'uint8' or
  %   'uint16'), ValueRange (C×2 in im's values, 16-bit uploads).
  %   Without render settings the viewer chooses the first look (dark at the background,
  %   bright near the top of the histogram, an opacity at which rays do not saturate).
  %
  %   When no viewer answers on the figure's port, `leverjs` is started (the command in
  %   LEVERSC_LEVERJS, else leverjs on PATH, else this project's scripts/leverjs), as the
  %   Python clients do. With LEVERSC_TOKEN set, every request carries it as a Bearer token.
  %
  %   Properties viewParams, renderParams and uiParams are read from the viewer whenever they
  %   are read and the whole set is posted whenever one is assigned, including parts of it:
  %     lsc.renderParams(1).alpha = 1;
  %     lsc.viewParams.planeCenter(3) = 85;
  %     lsc.viewParams.worldRot = reshape(eye(4), 16, 1);
  %   Methods: get_rendered_frame, pick, info, draw_complete, wait_for_draw, close.
  %   Every refusal of the viewer is an error (identifier leversc:refused) carrying the
  %   viewer's own message.

  properties (SetAccess = private)
    figNumber     % figure number; the viewer listens on port 3000 + figNumber
    url           % http://localhost:<port>
    timeout = 60  % seconds to wait for a viewer to start, for a request, for drawing
    pixelFormat = ''  % the PixelFormat the last image was sent in ('uint8' or 'uint16')
  end

  properties (Dependent)
    viewParams    % struct, see SPEC §5 (GET when read, POST of the whole set when assigned)
    renderParams  % struct array, one element per channel
    uiParams      % struct of strings ('none' hides)
  end

  properties (Access = private)
    token = ''
    process = []        % java.lang.Process of a viewer this object started
    logFile = ''        % where that viewer's output goes
    startArgs = {}
    uint16Refused = false
  end

  properties (Constant, Hidden)
    BASE_PORT = 3000
    CHANNELS_PER_PART = 4
  end

  methods
    function obj = leversc(im, imD, figNumber, varargin)
      if nargin >= 1 && ischar(im)  % leversc('Name', value, ...)
        given = {im};
        if nargin >= 2, given{end + 1} = imD; end
        if nargin >= 3, given{end + 1} = figNumber; end
        varargin = [given, varargin];
        im = []; imD = []; figNumber = 1;
      else
        if nargin < 1, im = []; end
        if nargin < 2, imD = []; end
        if nargin < 3 || isempty(figNumber), figNumber = 1; end
      end
      opts = leversc.parse_options(varargin);
      if ~(isnumeric(figNumber) && isscalar(figNumber) && figNumber == round(figNumber) ...
           && figNumber >= 1 && figNumber <= 65535 - leversc.BASE_PORT)
        error('leversc:badArgument', 'figNumber must be an integer from 1, got %s', ...
              mat2str(figNumber));
      end
      obj.figNumber = double(figNumber);
      obj.url = sprintf('http://localhost:%d', leversc.BASE_PORT + obj.figNumber);
      obj.timeout = opts.Timeout;
      obj.token = opts.Token;
      obj.startArgs = opts.StartArgs;
      leversc.ensure_java();
      if ~obj.answers()
        if ~opts.Start
          error('leversc:noViewer', 'no viewer answers on %s', obj.url);
        end
        obj.start_viewer();
      end
      if ~isempty(im)
        obj.show(im, imD);
      end
    end

    function image = show(obj, im, imD)
      %SHOW  Sends a new image to the figure: lsc.show(im, imD). Answers /info's image.
      if nargin < 3, imD = []; end
      format = leversc.pixel_format(im, imD);
      if strcmp(format, 'auto')
        if isa(im, 'uint8') || islogical(im) || obj.uint16Refused
          format = 'uint8';
        else
          format = 'uint16';
          try
            image = obj.send_image(im, imD, format);
            return;
          catch err
            % A viewer that takes only uint8 names the field it refused.
            if ~strcmp(err.identifier, 'leversc:refused') ...
                || isempty(strfind(err.message, 'PixelFormat'))
              rethrow(err);
            end
            obj.uint16Refused = true;
            warning('leversc:uint8Fallback', ...
                    'this viewer takes only 8-bit images (%s); sending the image at 8 bits', ...
                    err.message);
            format = 'uint8';
          end
        end
      end
      image = obj.send_image(im, imD, format);
    end

    function v = get.viewParams(obj)
      v = obj.get_json('/viewParams');
    end

    function set.viewParams(obj, v)
      obj.post_json('/viewParams', v);
    end

    function v = get.renderParams(obj)
      v = obj.get_json('/renderParams');
    end

    function set.renderParams(obj, v)
      % A 1-channel struct array encodes as one object, which the viewer reads as channel 1.
      obj.post_json('/renderParams', v);
    end

    function v = get.uiParams(obj)
      v = obj.get_json('/uiParams');
    end

    function set.uiParams(obj, v)
      obj.post_json('/uiParams', v);
    end

    function s = info(obj)
      %INFO  What the viewer says about itself and its image (/info).
      s = obj.get_json('/info');
    end

    function done = draw_complete(obj)
      %DRAW_COMPLETE  True once every change accepted so far is drawn.
      done = isequal(obj.get_json('/drawComplete'), true);
    end

    function wait_for_draw(obj)
      %WAIT_FOR_DRAW  Waits until every change so far is drawn (errors after the timeout).
      t0 = tic;
      while ~obj.draw_complete()
        if toc(t0) > obj.timeout
          error('leversc:timeout', 'drawing did not complete within %g s', obj.timeout);
        end
        pause(0.02);
      end
    end

    function frame = get_rendered_frame(obj, width, height)
      %GET_RENDERED_FRAME  The current view, once drawn, as an H×W×3 uint8 array.
      %   get_rendered_frame(lsc, width, height) renders it offscreen at that size instead.
      obj.wait_for_draw();
      query = '?format=rgb';
      if nargin > 1
        if nargin < 3
          error('leversc:badArgument', 'give both width and height, or neither');
        end
        query = sprintf('%s&width=%d&height=%d', query, round(width), round(height));
      end
      r = obj.request('GET', ['/screenCap' query]);
      w = str2double(r.headers.width);
      h = str2double(r.headers.height);
      if ~isnan(w) && ~isnan(h)
        if numel(r.body) ~= w * h * 3
          error('leversc:badAnswer', 'screenCap sent %d bytes for a %d×%d frame', ...
                numel(r.body), w, h);
        end
        frame = permute(reshape(r.body, 3, w, h), [3 2 1]);
      else
        % A viewer without the raw form answers PNG.
        frame = leversc.decode_png(r.body);
      end
    end

    function p = pick(obj, x, y)
      %PICK  What lies under pixel (x, y) of the render area (0-based, x right, y down), on
      %   the sampling plane: struct with voxel [x y z] (0-based: im(y+1, x+1, z+1, :)),
      %   inside, time, values (normalized per channel), raw (im's own values), position.
      p = obj.get_json(sprintf('/pick?x=%.17g&y=%.17g', x, y));
    end

    function close(obj)
      %CLOSE  Stops the viewer this object started, if any (a viewer it found running stays).
      if ~isempty(obj.process)
        if obj.process.isAlive()
          obj.process.destroy();
          t0 = tic;
          while obj.process.isAlive() && toc(t0) < 20
            pause(0.05);
          end
        end
        obj.process = [];
      end
      if ~isempty(obj.logFile) && exist(obj.logFile, 'file')
        delete(obj.logFile);  % the stopped viewer's output is no longer needed
      end
      obj.logFile = '';
    end
  end

  methods (Access = private)
    function image = send_image(obj, im, imD, format)
      [chunks, contentType] = leversc.encode_loadfig(im, imD, format);
      r = obj.request('POST', '/loadfig', chunks, contentType);
      image = leversc.decode_json(r.body);
      obj.pixelFormat = format;
    end

    function ok = answers(obj)
      try
        obj.request('GET', '/info', {}, '', 1);
        ok = true;
      catch err
        if strcmp(err.identifier, 'leversc:noViewer')
          ok = false;
        else
          rethrow(err);
        end
      end
    end

    function start_viewer(obj)
      command = leversc.find_leverjs();
      % The JVM's environment is a copy taken when it started, and Java's own map of it is
      % out of reach here (module rules): `env` hands over what may have changed since (a
      % PATH set in this session; the token, which the viewer then demands). A token the JVM
      % does not hold already goes through the child's stdin, never its command line.
      inherited = javaMethod('getenv', 'java.lang.System', 'LEVERSC_TOKEN');
      viaStdin = ~isempty(obj.token) && ~strcmp(char(inherited), obj.token);
      args = javaObject('java.util.ArrayList');
      args.add('env');
      if isempty(obj.token)
        args.add('-u');
        args.add('LEVERSC_TOKEN');
      end
      args.add(['PATH=' getenv('PATH')]);
      if viaStdin
        args.add('sh');
        args.add('-c');
        args.add('IFS= read -r LEVERSC_TOKEN; export LEVERSC_TOKEN; exec "$@" </dev/null');
        args.add('sh');
      end
      args.add(command);
      args.add(sprintf('--port=%d', leversc.BASE_PORT + obj.figNumber));
      args.add(sprintf('--title=figure %d', obj.figNumber));
      for k = 1:numel(obj.startArgs)
        args.add(obj.startArgs{k});
      end
      obj.logFile = [tempname() '-leverjs.log'];
      pb = javaObject('java.lang.ProcessBuilder', args);
      pb.redirectErrorStream(true);
      pb.redirectOutput(javaObject('java.io.File', obj.logFile));
      obj.process = pb.start();
      in = obj.process.getOutputStream();
      if viaStdin
        in.write(typecast(unicode2native([obj.token sprintf('\n')], 'UTF-8'), 'int8'));
      end
      in.close();
      t0 = tic;
      while toc(t0) < obj.timeout
        if ~obj.process.isAlive()
          code = obj.process.exitValue();
          obj.process = [];
          error('leversc:noViewer', 'the viewer (%s) exited (%d): %s', command, code, ...
                strtrim(leversc.read_text(obj.logFile)));
        end
        if obj.answers()
          return;
        end
        pause(0.1);
      end
      obj.close();
      error('leversc:noViewer', 'the viewer did not answer on %s within %g s', obj.url, ...
            obj.timeout);
    end

    function v = get_json(obj, path)
      r = obj.request('GET', path);
      v = leversc.decode_json(r.body);
    end

    function v = post_json(obj, path, value)
      body = unicode2native(jsonencode(value), 'UTF-8');
      r = obj.request('POST', path, {body}, 'application/json');
      v = leversc.decode_json(r.body);
    end

    function r = request(obj, method, path, chunks, contentType, timeoutSeconds)
      % One HTTP request through java.net.HttpURLConnection: the same path in MATLAB and
      % Octave, for binary bodies too, and the error body (the viewer's message) is readable.
      if nargin < 4, chunks = {}; end
      if nargin < 6, timeoutSeconds = obj.timeout; end
      address = javaObject('java.net.URL', [obj.url path]);  % (MATLAB indexes no call's result)
      conn = address.openConnection();
      conn.setRequestMethod(method);
      conn.setConnectTimeout(round(1000 * min(timeoutSeconds, 5)));
      conn.setReadTimeout(round(1000 * timeoutSeconds));
      conn.setUseCaches(false);
      if ~isempty(obj.token)
        conn.setRequestProperty('Authorization', ['Bearer ' obj.token]);
      end
      try
        if ~isempty(chunks)
          total = 0;
          for k = 1:numel(chunks)
            total = total + numel(chunks{k});
          end
          conn.setDoOutput(true);
          conn.setRequestProperty('Content-Type', contentType);
          conn.setFixedLengthStreamingMode(int64(total));
          try
            out = conn.getOutputStream();
            for k = 1:numel(chunks)
              if ~isempty(chunks{k})
                out.write(typecast(chunks{k}(:)', 'int8'));
              end
            end
            out.close();
          catch writeErr
            % A viewer that refuses a body early (413) closes the connection: its answer
            % says why.
            try
              conn.getResponseCode();
            catch
              rethrow(writeErr);
            end
          end
        end
        status = conn.getResponseCode();
      catch err
        msg = err.message;
        if ~isempty(strfind(msg, 'Connection refused')) ...
            || ~isempty(strfind(msg, 'ConnectException'))
          error('leversc:noViewer', 'no viewer answers on %s', obj.url);
        end
        error('leversc:noViewer', 'request to %s%s failed: %s', obj.url, path, msg);
      end
      if status >= 400
        stream = conn.getErrorStream();
      else
        stream = conn.getInputStream();
      end
      r.status = status;
      r.body = leversc.read_stream(stream);
      r.headers.width = char(conn.getHeaderField('X-Frame-Width'));
      r.headers.height = char(conn.getHeaderField('X-Frame-Height'));
      if status >= 400
        text = native2unicode(r.body(:)', 'UTF-8');
        message = text;
        try
          answer = jsondecode(text);
          if isstruct(answer) && isfield(answer, 'error')
            message = answer.error;
          end
        catch
        end
        if isempty(message)
          message = char(conn.getResponseMessage());
        end
        error('leversc:refused', '%s (HTTP %d)', message, status);
      end
    end
  end

  methods (Static)
    function [chunks, contentType, header] = encode_loadfig(im, imD, format)
      %ENCODE_LOADFIG  The multipart body of POST /loadfig (SPEC §6) for im(y, x, z, c, t).
      %   Returns the body as a cell of uint8 row vectors (to be sent one after the other),
      %   the Content-Type with its boundary, and the header struct.
      if nargin < 2, imD = []; end
      if nargin < 3, format = leversc.pixel_format(im, imD); end
      if strcmp(format, 'auto')
        if isa(im, 'uint8') || islogical(im), format = 'uint8'; else, format = 'uint16'; end
      end
      if ~(isnumeric(im) || islogical(im)) || ~isreal(im)
        error('leversc:badImage', 'im must be a real numeric or logical array, got %s', class(im));
      end
      if ndims(im) > 5
        error('leversc:badImage', ...
              'im must be (y, x, z, c) or (y, x, z, c, t), got %d dimensions', ...
              ndims(im));
      end
      sz = [size(im), ones(1, 5)];
      Y = sz(1); X = sz(2); Z = sz(3); C = sz(4); T = sz(5);
      if any(sz(1:5) == 0)
        error('leversc:badImage', 'im has an empty axis: size %s', mat2str(size(im)));
      end
      if any([X Y Z] > 65535)
        error('leversc:badImage', ...
              'each of x, y, z must be at most 65535 voxels, got %d×%d×%d', ...
              X, Y, Z);
      end
      header = struct();
      header.Dimensions = [X, Y, Z];
      header.NumberOfChannels = C;
      header.ChannelNames = leversc.channel_names(imD, C);
      header.PixelPhysicalSize = leversc.voxel_size(imD);
      header.PixelFormat = format;
      header.NumberOfFrames = T;
      if isstruct(imD) && isfield(imD, 'PhysicalUnit') && ~isempty(imD.PhysicalUnit)
        header.PhysicalUnit = char(imD.PhysicalUnit);
      end
      leversc.check_declared(imD, header);
      switch format
        case 'uint8'
          data = leversc.to_uint8(im);
        case 'uint16'
          [data, scale] = leversc.to_uint16(im);
          if ~isempty(scale)
            header.RawScale = num2cell(scale, 2);  % code q means offset + step·q (SPEC §6)
          end
          if isstruct(imD) && isfield(imD, 'ValueRange') && ~isempty(imD.ValueRange)
            vr = double(imD.ValueRange);
            if ~isequal(size(vr), [C 2]) || any(vr(:, 1) > vr(:, 2))
              error('leversc:badImage', 'imD.ValueRange must be %d×2 [min max] rows', C);
            end
            header.ValueRange = num2cell(vr, 2);  % a list of pairs, one channel too
          end
        otherwise
          error('leversc:badImage', ...
                'imD.PixelFormat must be ''auto'', ''uint8'' or ''uint16'', got ''%s''', ...
                format);
      end
      boundary = sprintf('%02x', floor(rand(1, 16) * 256));
      contentType = ['multipart/form-data; boundary=' boundary];
      crlf = sprintf('\r\n');
      text = @(s) unicode2native(s, 'UTF-8');
      chunks = {text(['--' boundary crlf ...
                      'Content-Disposition: form-data; name="header"' crlf ...
                      'Content-Type: application/json' crlf crlf ...
                      jsonencode(header) crlf])};
      part = 0;
      for t = 1:T
        for first = 1:leversc.CHANNELS_PER_PART:C
          chs = first:min(first + leversc.CHANNELS_PER_PART - 1, C);
          n = numel(chs);
          % (c, x, y, z): the part's channels fastest, then x, then y, z slowest.
          block = permute(data(:, :, :, chs, t), [4 2 1 3]);
          if strcmp(format, 'uint16')
            block = leversc.little_endian(block(:)');
          else
            block = block(:)';
          end
          disposition = sprintf('form-data; name="lbins"; filename="lbin%d"', part);
          chunks{end + 1} = text(['--' boundary crlf ...
                                  'Content-Disposition: ' disposition crlf ...
                                  'Content-Type: application/octet-stream' crlf crlf]); %#ok<AGROW>
          chunks{end + 1} = leversc.big_endian_u16([n X Y Z]); %#ok<AGROW>
          chunks{end + 1} = block; %#ok<AGROW>
          chunks{end + 1} = text(crlf); %#ok<AGROW>
          part = part + 1;
        end
      end
      chunks{end + 1} = text(['--' boundary '--' crlf]);
    end

    function out = to_uint8(im)
      %TO_UINT8  uint8 as it is; logical as 0/255; other types each channel's min…max → 0…255
      %   over all time points (non-finite values count as the minimum).
      out = leversc.normalize(im, 255, 'uint8');
    end

    function [out, scale] = to_uint16(im)
      %TO_UINT16  The uint16 codes sent for im, and how they map back to im's values:
      %   scale is C×2 [offset step] per channel (the header's RawScale: code q means
      %   offset + step·q), or [] where the codes are the values. uint16, and arrays of whole
      %   numbers in 0…65535 (camera counts held as double, say), are sent as they are;
      %   logical as 0/65535. Other whole numbers whose channel range fits 65535 levels (int16,
      %   int32, …) are shifted by the channel's minimum (exact); anything else is quantized
      %   over the channel's min…max over all time points (within one step), non-finite values
      %   as the minimum.
      scale = [];
      if ~isa(im, 'uint16') && ~islogical(im) && isnumeric(im) && ~isempty(im)
        v = im(:);
        if all(v >= 0 & v <= 65535 & v == round(v))  % false for NaN and Inf
          out = uint16(im);
          return;
        end
        [out, scale] = leversc.shift_or_quantize(im);
        return;
      end
      out = leversc.normalize(im, 65535, 'uint16');
    end
  end

  methods (Static, Hidden)
    function [out, scale] = shift_or_quantize(im)
      sz = [size(im), ones(1, 5)];
      out = zeros(sz(1:5), 'uint16');
      scale = repmat([0 1], sz(4), 1);
      for c = 1:sz(4)
        [ch, lo, hi] = leversc.finite_channel(im, c);
        if isempty(lo)
          continue;
        end
        if hi - lo <= 65535 && all(ch(:) == round(ch(:)))
          out(:, :, :, c, :) = uint16(ch - lo);
          scale(c, :) = [lo 1];
        elseif hi > lo
          out(:, :, :, c, :) = uint16(round((ch - lo) * (65535 / (hi - lo))));
          scale(c, :) = [lo (hi - lo) / 65535];
        else
          scale(c, :) = [lo 1];
        end
      end
    end

    function frame = decode_png(bytes)
      %DECODE_PNG  An H×W×3 uint8 frame from PNG bytes (imread reads files only).
      tmp = [tempname() '.png'];
      cleanup = onCleanup(@() leversc.delete_quietly(tmp));
      fid = fopen(tmp, 'w');
      fwrite(fid, bytes, 'uint8');
      fclose(fid);
      frame = imread(tmp);
      if size(frame, 3) == 1
        frame = repmat(frame, [1 1 3]);
      end
      frame = uint8(frame(:, :, 1:3));
    end

    function ensure_java()
      %ENSURE_JAVA  In Octave, points JAVA_HOME at a JDK before the JVM starts, if needed.
      % Octave loads the JVM from JAVA_HOME (default: /usr/lib/jvm/default-java), which a JDK
      % installed without Debian's default-java does not provide: take the `java` on PATH.
      persistent checked
      if ~isempty(checked) || ~exist('OCTAVE_VERSION', 'builtin')
        return;
      end
      checked = true;
      home = getenv('JAVA_HOME');
      if isempty(home)
        home = '/usr/lib/jvm/default-java';
      end
      if leversc.has_jvm(home)
        return;
      end
      [status, java] = system('command -v java');
      if status == 0
        resolved = canonicalize_file_name(strtrim(java));
        candidate = fileparts(fileparts(resolved));  % .../bin/java → the JDK
        if leversc.has_jvm(candidate)
          setenv('JAVA_HOME', candidate);
        end
      end
    end

    function bytes = read_stream_through_file(stream)
      % Java 8's way to drain a stream into an array MATLAB can read (a Java array passed
      % to read(byte[]) comes back as a copy, unfilled): copy it to a temporary file.
      leversc.ensure_java();
      tmp = [tempname() '.leversc'];
      cleanup = onCleanup(@() leversc.delete_quietly(tmp));
      file = javaObject('java.io.File', tmp);
      javaMethod('copy', 'java.nio.file.Files', stream, file.toPath(), ...
                 javaArray('java.nio.file.CopyOption', 0));
      stream.close();
      fid = fopen(tmp, 'r');
      bytes = fread(fid, Inf, '*uint8');
      fclose(fid);
    end
  end

  methods (Static, Access = private)
    function out = normalize(im, top, cls)
      if isa(im, cls)
        out = im;
        return;
      end
      if islogical(im)
        out = cast(im, cls) * top;
        return;
      end
      sz = [size(im), ones(1, 5)];
      out = zeros(sz(1:5), cls);
      for c = 1:sz(4)
        [ch, lo, hi] = leversc.finite_channel(im, c);
        if isempty(lo)
          continue;
        end
        if hi > lo
          out(:, :, :, c, :) = cast(round((ch - lo) * (top / (hi - lo))), cls);
        end
      end
    end

    function [ch, lo, hi] = finite_channel(im, c)
      % Channel c of im over all time points as double, its non-finite values set to its
      % finite minimum; lo and hi are that minimum and maximum, [] where nothing is finite.
      ch = double(im(:, :, :, c, :));
      finite = isfinite(ch);
      lo = [];
      hi = [];
      if any(finite(:))
        lo = min(ch(finite));
        hi = max(ch(finite));
        ch(~finite) = lo;
      end
    end

    function b = big_endian_u16(values)
      v = double(values(:)');
      b = uint8(reshape([floor(v / 256); mod(v, 256)], 1, []));
    end

    function b = little_endian(values)
      [~, ~, endian] = computer();
      if endian == 'B'
        values = swapbytes(values);
      end
      b = typecast(values, 'uint8');
    end

    function format = pixel_format(im, imD) %#ok<INUSL>
      format = 'auto';
      if isstruct(imD) && isfield(imD, 'PixelFormat') && ~isempty(imD.PixelFormat)
        format = lower(char(imD.PixelFormat));
      end
    end

    function names = channel_names(imD, C)
      if isstruct(imD) && isfield(imD, 'ChannelNames') && ~isempty(imD.ChannelNames)
        names = imD.ChannelNames;
        if ischar(names)
          names = cellstr(names);
        elseif isa(names, 'string')
          names = cellstr(names);
        end
        if ~iscellstr(names)
          error('leversc:badImage', 'imD.ChannelNames must be a cell array of strings');
        end
        if numel(names) ~= C
          error('leversc:badImage', 'imD.ChannelNames has %d names for %d channels', ...
                numel(names), C);
        end
        names = reshape(names, 1, []);
      else
        names = arrayfun(@(c) sprintf('Channel %d', c), 1:C, 'UniformOutput', false);
      end
    end

    function s = voxel_size(imD)
      s = [1, 1, 1];
      if isstruct(imD) && isfield(imD, 'PixelPhysicalSize') && ~isempty(imD.PixelPhysicalSize)
        s = double(imD.PixelPhysicalSize(:)');
        if numel(s) ~= 3 || any(~(s > 0)) || any(isinf(s))
          error('leversc:badImage', 'imD.PixelPhysicalSize must be three numbers > 0, got %s', ...
                mat2str(imD.PixelPhysicalSize));
        end
      end
    end

    function check_declared(imD, header)
      % Fields the original clients' imD may carry must agree with the array.
      if ~isstruct(imD), return; end
      if isfield(imD, 'Dimensions') && ~isempty(imD.Dimensions) ...
          && ~isequal(double(imD.Dimensions(:)'), header.Dimensions)
        error('leversc:badImage', 'imD.Dimensions %s disagree with the image (x, y, z = %s)', ...
              mat2str(imD.Dimensions), mat2str(header.Dimensions));
      end
      if isfield(imD, 'NumberOfChannels') && ~isempty(imD.NumberOfChannels) ...
          && imD.NumberOfChannels ~= header.NumberOfChannels
        error('leversc:badImage', 'imD.NumberOfChannels is %d, the image has %d channels', ...
              imD.NumberOfChannels, header.NumberOfChannels);
      end
      if isfield(imD, 'NumberOfFrames') && ~isempty(imD.NumberOfFrames) ...
          && imD.NumberOfFrames ~= header.NumberOfFrames
        error('leversc:badImage', 'imD.NumberOfFrames is %d, the image has %d time points', ...
              imD.NumberOfFrames, header.NumberOfFrames);
      end
    end

    function opts = parse_options(args)
      opts = struct('StartArgs', {{}}, 'Start', true, 'Timeout', 60, ...
                    'Token', getenv('LEVERSC_TOKEN'));
      if mod(numel(args), 2) ~= 0
        error('leversc:badArgument', 'options come in name, value pairs');
      end
      names = fieldnames(opts);
      for k = 1:2:numel(args)
        hit = find(strcmpi(args{k}, names));
        if isempty(hit)
          error('leversc:badArgument', 'unknown option %s (known: %s)', char(args{k}), ...
                strjoin(names', ', '));
        end
        opts.(names{hit}) = args{k + 1};
      end
      if ischar(opts.StartArgs), opts.StartArgs = {opts.StartArgs}; end
      if ~iscellstr(opts.StartArgs)
        error('leversc:badArgument', 'StartArgs must be a cell array of strings');
      end
      if ~(isnumeric(opts.Timeout) && isscalar(opts.Timeout) && opts.Timeout > 0)
        error('leversc:badArgument', 'Timeout must be a number of seconds > 0');
      end
    end

    function command = find_leverjs()
      command = getenv('LEVERSC_LEVERJS');
      if ~isempty(command)
        return;
      end
      dirs = strsplit(getenv('PATH'), pathsep);
      for k = 1:numel(dirs)
        candidate = fullfile(dirs{k}, 'leverjs');
        if ~isempty(dirs{k}) && exist(candidate, 'file') == 2
          command = candidate;
          return;
        end
      end
      % This client beside the viewer's sources: its scripts/leverjs.
      here = fileparts(mfilename('fullpath'));
      candidate = fullfile(fileparts(here), 'scripts', 'leverjs');
      if exist(candidate, 'file') == 2
        command = candidate;
        return;
      end
      error('leversc:noViewer', ['no viewer answers and no `leverjs` is on PATH ' ...
             '(set LEVERSC_LEVERJS to the viewer''s scripts/leverjs)']);
    end

    function ok = has_jvm(home)
      ok = exist(fullfile(home, 'lib', 'server', 'libjvm.so'), 'file') == 2 ...
           || exist(fullfile(home, 'jre', 'lib', 'amd64', 'server', 'libjvm.so'), 'file') == 2 ...
           || exist(fullfile(home, 'lib', 'server', 'libjvm.dylib'), 'file') == 2;
    end

    function bytes = read_stream(stream)
      % byte[] comes back as int8 in both environments; InputStream.readAllBytes needs
      % Java 9 (MATLAB before R2023b runs Java 8), where a temporary file does the copy.
      persistent hasReadAll
      if isempty(stream)
        bytes = zeros(0, 1, 'uint8');
        return;
      end
      if isempty(hasReadAll) || hasReadAll
        try
          bytes = typecast(int8(stream.readAllBytes()), 'uint8');
          bytes = bytes(:);
          stream.close();
          hasReadAll = true;
          return;
        catch
          hasReadAll = false;
        end
      end
      bytes = leversc.read_stream_through_file(stream);
    end

    function v = decode_json(bytes)
      text = native2unicode(bytes(:)', 'UTF-8');
      if isempty(text)
        v = [];
      else
        v = jsondecode(text);
      end
    end

    function text = read_text(path)
      text = '';
      fid = fopen(path, 'r');
      if fid >= 0
        text = fread(fid, [1 Inf], '*char');
        fclose(fid);
      end
    end

    function delete_quietly(path)
      if exist(path, 'file') == 2
        delete(path);
      end
    end
  end
end
