classdef counting_property < handle
  %COUNTING_PROPERTY  A dependent property that counts its reads and writes (for the tests).
  properties (Dependent)
    value
  end
  properties
    stored = struct('planeCenter', [1; 2; 3], 'list', struct('alpha', {0.5; 0.7}))
    gets = 0
    sets = 0
  end
  methods
    function v = get.value(obj)
      obj.gets = obj.gets + 1;
      v = obj.stored;
    end
    function set.value(obj, v)
      obj.sets = obj.sets + 1;
      obj.stored = v;
    end
  end
end
