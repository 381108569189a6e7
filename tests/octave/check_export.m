% The .m export, checked in Octave: the function returns M and its parts, the blocks, Fu, blk and
% N, and at lfrc's check points (1) Fu matches the model's values written beside them, (2) so does
% Fu(N(s), Delta) over the parameter blocks alone (the mussv hand-off), and (3) with octave-control,
% lft(ss(Delta), ss(M)) built from the exported parts: the LFR as the control package reads it.
%   octave --no-gui --quiet tests/octave/check_export.m FILE.m [FILE.m ...]
1;
function t = lfrc_coordinates(lfr, p)
    % the blocks' coordinates of physical values (as the exported function's own subfunction)
    t = p(:);
    if lfr.normalized
        t = (t - [lfr.parameters.gamma]') ./ ([lfr.parameters.alpha]' - [lfr.parameters.beta]' .* t);
    end
end

files = argv();
if isempty(files)
    error('usage: check_export.m FILE.m ...');
end
addpath(fileparts(mfilename('fullpath')));  % octave_control, figure_text
control = octave_control();
failed = 0;
for f = 1:numel(files)
    [directory, name] = fileparts(files{f});
    addpath(directory);
    lfr = feval(name);
    rmpath(directory);
    n = sum([lfr.blocks.size]);
    assert(n == lfr.n, 'the block sizes add up to the size of A');
    assert(isequal(lfr.M, [lfr.A lfr.B; lfr.C lfr.D]), 'M = [A B; C D]');
    parameterBlocks = lfr.blocks([lfr.blocks.parameter] > 0);
    assert(isequal(lfr.blk, [-[parameterBlocks.size]' zeros(numel(parameterBlocks), 1)]), 'blk: [-r 0] per block');
    worst = 0;
    worstMu = 0;
    worstControl = 0;
    for k = 1:size(lfr.check.values, 1)
        p = lfr.check.values(k, :);
        model = lfr.check.G(:, :, k);
        if lfr.dynamic
            s = lfr.check.s(k);
            G = lfr.Fu(p, s);
        else
            G = lfr.Fu(p);
        end
        worst = max(worst, norm(G - model) / max(1, norm(model)));
        % Fu by name gives the same value as Fu by position.
        byName = cell2struct(num2cell(p), {lfr.parameters.name}, 2);
        if lfr.dynamic
            assert(norm(lfr.Fu(byName, s) - G) <= 1e-12 * max(1, norm(G)), 'Fu by name');
        else
            assert(norm(lfr.Fu(byName) - G) <= 1e-12 * max(1, norm(G)), 'Fu by name');
        end
        % mussv's N (normalized LFRs): the parameter blocks' coordinates t, in blk's order.
        if ~lfr.normalized
            muValue = model;
        elseif lfr.dynamic
            N = lfr.N(s);
        else
            N = lfr.N();
        end
        t = [];
        for b = 1:numel(parameterBlocks)
            q = parameterBlocks(b).parameter;
            value = p(q);
            if lfr.normalized
                value = (value - lfr.parameters(q).gamma) / (lfr.parameters(q).alpha - lfr.parameters(q).beta * value);
            end
            t = [t; value * ones(parameterBlocks(b).size, 1)];
        end
        r = numel(t);
        Dt = diag(t);
        if lfr.normalized
            muValue = N(r+1:end, r+1:end) + N(r+1:end, 1:r) * Dt * ((eye(r) - N(1:r, 1:r) * Dt) \ N(1:r, r+1:end));
        end
        worstMu = max(worstMu, norm(muValue - model) / max(1, norm(model)));
        if control
            % Delta as an ss object (the integrator 1/s as ss(0, 1, 1, 0)), closed around ss(M) by lft.
            pick = lfr.pick;
            values = pick(:, 1:1 + numel(lfr.parameters)) * [1; lfrc_coordinates(lfr, p)];
            if lfr.dynamic
                integrator = find(pick(:, end));
                static = setdiff(1:lfr.n, integrator);
                order = [integrator' static];
                Delta = append(ss(zeros(numel(integrator)), eye(numel(integrator)), eye(numel(integrator)), zeros(numel(integrator))), ...
                               ss(diag(values(static))));
            else
                order = 1:lfr.n;
                Delta = ss(diag(values));
            end
            q = size(lfr.D, 1);
            m = size(lfr.D, 2);
            permuted = lfr.M([order, lfr.n + (1:q)], [order, lfr.n + (1:m)]);
            closed = lft(Delta, ss(permuted), lfr.n, lfr.n);
            [a, b, c, d] = ssdata(closed);
            if lfr.dynamic
                value = c * ((s * eye(size(a, 1)) - a) \ b) + d;
            else
                value = d;
            end
            worstControl = max(worstControl, norm(value - model) / max(1, norm(model)));
        end
    end
    viaN = figure_text(worstMu, lfr.normalized, 'not normalized');
    viaControl = figure_text(worstControl, control, 'no octave-control');
    printf('%s: %d blocks, order %d, %d points, largest relative error %.2e, via N (mussv) %s, via lft/ss %s\n', ...
           files{f}, numel(lfr.blocks), sum([parameterBlocks.size]), size(lfr.check.values, 1), worst, viaN, viaControl);
    if ~(worst <= 1e-8 && worstMu <= 1e-8 && worstControl <= 1e-8)
        printf('%s: FAILED, the LFR differs from the model\n', files{f});
        failed = failed + 1;
    end
end
if failed > 0
    error('%d of %d exports failed', failed, numel(files));
end

