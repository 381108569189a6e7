% An interconnection's export (lfrc realize FILE -o OUT.json, OUT.mat or OUT.m), checked in Octave: at
% every point of lfrc's check, Delta is built from the blocks (the real and complex parameters'
% coordinates by their maps, each full block its matrix over its bound, 1/s, 1) and Fu(M, Delta) is
% compared with the connection of the models' values written beside it; a .m function is evaluated by
% its own Fu, by its mussv matrix N(s) (normalized) and by octave-control's lft of ss(Delta) and ss(M) at
% its own check points.
%   octave --no-gui --quiet tests/octave/check_interconnection.m OUT.json OUT.mat OUT.m ...
1;
function z = matrix_of(rows, n, m)
    % a JSON matrix of [re, im] pairs, n x m
    a = reshape(rows, n, m, 2);
    z = a(:, :, 1) + 1i * a(:, :, 2);
end

function [M, blocks, points] = read_json(file)
    % the blocks as a cell of structs; each point: values (a struct by name), full, s, G
    x = jsondecode(fileread(file));
    M = x.M;
    blocks = x.blocks;
    if ~iscell(blocks)
        blocks = num2cell(blocks);
    end
    raw = x.check;
    if ~iscell(raw)
        raw = num2cell(raw);
    end
    points = cell(size(raw));
    for p = 1:numel(raw)
        q = raw{p};
        point = struct('values', struct(), 'full', struct(), 's', [], 'G', matrix_of(q.G, x.rows, x.cols));
        for name = fieldnames(q.values)'
            v = q.values.(name{1});
            point.values.(name{1}) = v(1) + 1i * v(2);
        end
        for name = fieldnames(q.full)'
            r = sqrt(numel(q.full.(name{1})) / 2);
            point.full.(name{1}) = matrix_of(q.full.(name{1}), r, r);
        end
        if ~isempty(q.s)
            point.s = q.s(1) + 1i * q.s(2);
        end
        points{p} = point;
    end
end

function [M, blocks, points] = read_mat(file)
    x = load(file);
    M = x.M;
    blocks = num2cell(x.blocks);
    names = {x.parameters.name};
    count = size(x.check_G, 3);
    points = cell(count, 1);
    for p = 1:count
        point = struct('values', struct(), 'full', struct(), 's', x.check_s(p), 'G', x.check_G(:, :, p));
        for k = 1:numel(names)
            point.values.(names{k}) = x.check_values(p, k);
        end
        for k = 1:numel(x.check_full)
            point.full.(x.check_full(k).name) = x.check_full(k).value(:, :, p);
        end
        points{p} = point;
    end
end

function value = block_value(b, point, centred)
    % a block's value at a check point: 1/s, 1, a full block's matrix over its bound, a parameter's t
    % (a complex one's centred at its nominal where asked: mussv's coordinates)
    r = b.size;
    t = @(x) (x - b.gamma) / (b.alpha - b.beta * x);
    switch b.kind
        case 'integrator'
            value = eye(r) / point.s;
        case 'constant'
            value = eye(r);
        case 'full'
            value = point.full.(b.name) / b.alpha;
        case 'complex'
            value = (t(point.values.(b.name)) - centred * t(b.nominal)) * eye(r);
        otherwise
            value = t(point.values.(b.name)) * eye(r);
    end
end

function [worst, count, frequencies, viaN, viaControl] = check_function(file, control)
    % the exported function at each of its check points: its own Fu (by name), its mussv matrix N(s)
    % (normalized systems), and with octave-control lft(ss(Delta), ss(M)) of its parts (1/s as ss(0, I, I, 0))
    [directory, name] = fileparts(file);
    addpath(directory);
    sys = feval(name);
    worst = 0; frequencies = 0; worstN = 0; worstControl = 0;
    count = numel(sys.check.points);
    relative = @(G, point) norm(G - point.G) / max(1, norm(point.G));
    integrator = strcmp({sys.blocks.kind}, 'integrator');
    for p = 1:count
        point = sys.check.points{p};
        worst = max(worst, relative(sys.Fu(point.values, point.s, point.full), point));
        if sys.normalized
            N = sys.N(point.s);
            Delta = [];
            for b = sys.blocks(~strcmp({sys.blocks.kind}, 'integrator') & ~strcmp({sys.blocks.kind}, 'constant'))
                Delta = blkdiag(Delta, block_value(b, point, true));
            end
            r = size(Delta, 1);
            GN = N(r+1:end, r+1:end) + N(r+1:end, 1:r) * Delta * ((eye(r) - N(1:r, 1:r) * Delta) \ N(1:r, r+1:end));
            worstN = max(worstN, relative(GN, point));
        end
        if control
            static = [];
            for b = sys.blocks(~integrator)
                static = blkdiag(static, block_value(b, point, false));
            end
            k = sum([sys.blocks(integrator).size]);
            coordinates = mat2cell(1:sys.n, 1, [sys.blocks.size]);
            order = [coordinates{integrator}, coordinates{~integrator}];
            if k > 0
                Delta = append(ss(zeros(k), eye(k), eye(k), zeros(k)), ss(static));
            else
                Delta = ss(static);
            end
            [q, m] = size(sys.D);
            closed = lft(Delta, ss(sys.M([order, sys.n + (1:q)], [order, sys.n + (1:m)])), sys.n, sys.n);
            [a, bb, c, d] = ssdata(closed);
            value = d;
            if k > 0
                value = c * ((point.s * eye(size(a, 1)) - a) \ bb) + d;
            end
            worstControl = max(worstControl, relative(value, point));
        end
        frequencies = frequencies + (~isempty(point.s) && real(point.s) == 0);
    end
    viaN = figure_text(worstN, sys.normalized, 'not normalized');
    viaControl = figure_text(worstControl, control, 'no octave-control');
    worst = max([worst, worstN, worstControl]);
end

files = argv();
addpath(fileparts(mfilename('fullpath')));  % octave_control, figure_text
control = octave_control();
if isempty(files)
    error('usage: check_interconnection.m OUT.json|OUT.mat ...');
end
failed = 0;
for f = 1:numel(files)
    [~, ~, extension] = fileparts(files{f});
    if strcmp(extension, '.m')
        [worst, count, frequencies, viaN, viaControl] = check_function(files{f}, control);
        printf(['%s: largest relative error %.2e at %d points (%d at s = j omega), by its Fu; via N (mussv) %s, ' ...
                'via lft/ss %s\n'], files{f}, worst, count, frequencies, viaN, viaControl);
        if ~(worst < 1e-8) || count < 200 || frequencies < 20
            failed = failed + 1;
        end
        continue
    end
    if strcmp(extension, '.mat')
        [M, blocks, points] = read_mat(files{f});
    else
        [M, blocks, points] = read_json(files{f});
    end
    n = 0;
    for k = 1:numel(blocks)
        n = n + blocks{k}.size;
    end
    A = M(1:n, 1:n); B = M(1:n, n+1:end); C = M(n+1:end, 1:n); D = M(n+1:end, n+1:end);
    worst = 0; frequencies = 0;
    for p = 1:numel(points)
        point = points{p};
        Delta = zeros(n);
        at = 0;
        for k = 1:numel(blocks)
            b = blocks{k};
            r = b.size;
            switch b.kind
                case 'integrator'
                    frequencies = frequencies + (real(point.s) == 0);
                    Delta(at+1:at+r, at+1:at+r) = eye(r) / point.s;
                case 'constant'
                    Delta(at+1:at+r, at+1:at+r) = eye(r);
                case 'full'
                    Delta(at+1:at+r, at+1:at+r) = point.full.(b.name) / b.alpha;
                otherwise  % a real or complex parameter: its coordinate t of the physical value
                    delta = point.values.(b.name);
                    if isfield(b, 'gamma') && ~isnan(b.gamma)
                        delta = (delta - b.gamma) / (b.alpha - b.beta * delta);
                    end
                    Delta(at+1:at+r, at+1:at+r) = delta * eye(r);
            end
            at = at + r;
        end
        G = D + C * Delta * ((eye(n) - A * Delta) \ B);
        worst = max(worst, norm(G - point.G) / max(1, norm(point.G)));
    end
    printf('%s: largest relative error %.2e at %d points (%d at s = j omega)\n', files{f}, worst, numel(points), ...
           frequencies);
    if ~(worst < 1e-8) || numel(points) < 200 || frequencies < 20
        failed = failed + 1;
    end
end
exit(failed > 0);
