function err = check_error(fn, identifier, fragment)
%CHECK_ERROR  fn() must raise an error with this identifier whose message contains fragment.
  try
    fn();
  catch err
    check(strcmp(err.identifier, identifier), 'expected error %s, got %s: %s', identifier, ...
          err.identifier, err.message);
    check(~isempty(strfind(err.message, fragment)), 'error message "%s" lacks "%s"', ...
          err.message, fragment);
    return;
  end
  error('check:failed', 'expected error %s (%s), none was raised', identifier, fragment);
end
