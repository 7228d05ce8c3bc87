function [passed, failed] = run_cases(cases)
%RUN_CASES  Runs test cases {name, @fn; ...}, one line each, and a closing 'N passed, N failed'.
  passed = 0;
  failed = 0;
  for k = 1:size(cases, 1)
    name = cases{k, 1};
    t0 = tic;
    try
      cases{k, 2}();
      passed = passed + 1;
      fprintf('ok - %s (%.1f s)\n', name, toc(t0));
    catch err
      failed = failed + 1;
      fprintf('FAIL - %s: %s\n', name, err.message);
      for s = 1:numel(err.stack)
        fprintf('    at %s line %d\n', err.stack(s).name, err.stack(s).line);
      end
    end
  end
  fprintf('%d passed, %d failed\n', passed, failed);
end
