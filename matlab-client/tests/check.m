function check(condition, varargin)
%CHECK  Fails the current test case with a message (sprintf arguments) unless condition holds.
  if ~(islogical(condition) || isnumeric(condition)) || isempty(condition) || ~all(condition(:))
    if isempty(varargin)
      error('check:failed', 'check failed');
    end
    error('check:failed', varargin{:});
  end
end
