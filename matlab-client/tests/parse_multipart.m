function parts = parse_multipart(body, contentType)
%PARSE_MULTIPART  Splits a multipart/form-data body (uint8) into parts: struct array with
%   name, filename, type (Content-Type) and data (uint8 row), strictly per RFC 2046.
  body = uint8(body(:)');
  tok = regexp(contentType, 'boundary=([^;]+)', 'tokens', 'once');
  check(~isempty(tok), 'no boundary in %s', contentType);
  delim = uint8(['--' tok{1}]);
  crlf = uint8([13 10]);
  starts = strfind(char(body), char(delim));
  check(~isempty(starts) && starts(1) == 1, 'the body does not start with the delimiter');
  parts = struct('name', {}, 'filename', {}, 'type', {}, 'data', {});
  for k = 1:numel(starts) - 1
    from = starts(k) + numel(delim);
    check(isequal(body(from:from + 1), crlf), 'delimiter %d is not followed by CRLF', k);
    to = starts(k + 1) - 3;  % the CRLF before the next delimiter belongs to it
    check(isequal(body(to + 1:to + 2), crlf), 'part %d does not end with CRLF', k);
    chunk = body(from + 2:to);
    sep = strfind(char(chunk), char([13 10 13 10]));
    check(~isempty(sep), 'part %d has no blank line after its headers', k);
    head = char(chunk(1:sep(1) - 1));
    p.name = '';
    p.filename = '';
    p.type = '';
    m = regexp(head, 'Content-Disposition: form-data; name="([^"]*)"(?:; filename="([^"]*)")?', ...
        'tokens', 'once');
    check(~isempty(m), 'part %d lacks Content-Disposition: %s', k, head);
    p.name = m{1};
    if numel(m) > 1, p.filename = m{2}; end
    t = regexp(head, 'Content-Type: ([^\r\n]*)', 'tokens', 'once');
    if ~isempty(t), p.type = t{1}; end
    p.data = chunk(sep(1) + 4:end);
    parts(end + 1) = p; %#ok<AGROW>
  end
  last = starts(end) + numel(delim);
  check(isequal(body(last:end), [uint8('--') 13 10]), ...
      'the body does not end with the closing delimiter');
end
