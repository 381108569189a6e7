% An interconnection's JSON (lfrc realize FILE -o OUT.json), checked in Octave: at every point of
% lfrc's check, Delta is built from the blocks (the real and complex parameters' coordinates by their
% maps, each full block its matrix over its bound, 1/s, 1) and Fu(M, Delta) is compared with the
% connection of the models' values written beside it.
%   octave --no-gui --quiet tests/octave/check_interconnection.m OUT.json [OUT.json ...]
1;
function z = complex_of(pair)
    % [re, im] pairs (the JSON's last dimension) as complex numbers
    pair = squeeze(pair);
    if isvector(pair) && numel(pair) == 2
        z = pair(1) + 1i * pair(2);
    else
        z = pair(:, :, 1) + 1i * pair(:, :, 2);
    end
end

function z = matrix_of(rows, n, m)
    % a JSON matrix of [re, im] pairs, n x m
    a = reshape(rows, n, m, 2);
    z = a(:, :, 1) + 1i * a(:, :, 2);
end

files = argv();
if isempty(files)
    error('usage: check_interconnection.m OUT.json ...');
end
failed = 0;
for f = 1:numel(files)
    x = jsondecode(fileread(files{f}));
    blocks = x.blocks;
    if ~iscell(blocks)
        blocks = num2cell(blocks);
    end
    n = 0;
    for k = 1:numel(blocks)
        n = n + blocks{k}.size;
    end
    M = x.M;
    A = M(1:n, 1:n); B = M(1:n, n+1:end); C = M(n+1:end, 1:n); D = M(n+1:end, n+1:end);
    worst = 0; frequencies = 0;
    points = x.check;
    if ~iscell(points)
        points = num2cell(points);
    end
    for p = 1:numel(points)
        point = points{p};
        Delta = zeros(n);
        at = 0;
        for k = 1:numel(blocks)
            b = blocks{k};
            r = b.size;
            switch b.kind
                case 'integrator'
                    s = complex_of(point.s);
                    frequencies = frequencies + (real(s) == 0);
                    Delta(at+1:at+r, at+1:at+r) = eye(r) / s;
                case 'constant'
                    Delta(at+1:at+r, at+1:at+r) = eye(r);
                case 'full'
                    value = matrix_of(point.full.(b.name), r, r);
                    Delta(at+1:at+r, at+1:at+r) = value / b.alpha;
                otherwise  % a real or complex parameter: its coordinate t of the physical value
                    delta = complex_of(point.values.(b.name));
                    if isfield(b, 'gamma')
                        delta = (delta - b.gamma) / (b.alpha - b.beta * delta);
                    end
                    Delta(at+1:at+r, at+1:at+r) = delta * eye(r);
            end
            at = at + r;
        end
        G = D + C * Delta * ((eye(n) - A * Delta) \ B);
        expected = matrix_of(point.G, x.rows, x.cols);
        worst = max(worst, norm(G - expected) / max(1, norm(expected)));
    end
    printf('%s: largest relative error %.2e at %d points (%d at s = j omega)\n', files{f}, worst, numel(points), ...
           frequencies);
    if ~(worst < 1e-8) || numel(points) < 200 || frequencies < 20
        failed = failed + 1;
    end
end
exit(failed > 0);
