function text = figure_text(worst, measured, why)
    % a check's largest error, or why it was not measured: '1.2e-15', 'none (not normalized)'
    if measured
        text = sprintf('%.2e', worst);
    else
        text = ['none (', why, ')'];
    end
end
